/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | granularDarcyFoam: gas-assisted silo discharge
   \\    /   O peration     | on OpenFOAM v1912
    \\  /    A nd           |
     \\/     M anipulation  |
-------------------------------------------------------------------------------
    Copyright (C) 2026 granularDarcyFoam developers
-------------------------------------------------------------------------------
License
    This file is part of granularDarcyFoam, built on OpenFOAM.

    OpenFOAM is free software: you can redistribute it and/or modify it
    under the terms of the GNU General Public License as published by
    the Free Software Foundation, either version 3 of the License, or
    (at your option) any later version.  See <http://www.gnu.org/licenses/>.

Application
    Test-ForchheimerDrag

Description
    Unit tests of libForchheimerDrag: Ergun permeabilities and pressure
    drops against hand-computed values, Darcy and constant laws, the
    mobility K and the pressure gradient round trip from the Darcy to the
    Forchheimer-dominated limit, and bad input.

\*---------------------------------------------------------------------------*/

#include "unitTest.H"
#include "ForchheimerDrag.H"
#include "IStringStream.H"

using namespace Foam;
using namespace unitTest;

dictionary dragDict(const string& body)
{
    IStringStream is("rhoF 1.2; etaF 1.8e-5; " + body);
    return dictionary(is);
}


int main()
{
    setUp();
    const dimensionedScalar d("d", dimLength, 538e-6);

    // --- Ergun against hand-computed values (python, Eq. 8) ------------------
    {
        ForchheimerDrag drag(dragDict("permeabilityModel Ergun;"), d);
        close("Ergun: kappa_v(0.6, 538um)", drag.kappaV(0.6),
            3.430447407407408e-10, 1e-12);
        close("Ergun: 1/kappa_i(0.6, 538um)",
            drag.permeability().invKappaI(0.6, 538e-6),
            1/1.7642300952380956e-08, 1e-12);
        close("Ergun: pressure drop at w = 0.01 m/s", drag.pressureGradient(0.01, 0.6),
            528.3722844488052, 1e-12);
        close("Ergun: pressure drop at w = 0.1 m/s", drag.pressureGradient(0.1, 0.6),
            5613.067640027086, 1e-12);
        close("Ergun: pressure drop at w = 1 m/s", drag.pressureGradient(1.0, 0.6),
            89065.15595417419, 1e-12);
        const vector g = drag.pressureGradient(vector(0, 0, -0.1), 0.6);
        close("Ergun: vector form is along w", g.z(), -5613.067640027086, 1e-12);

        // Macdonald et al. (1979), smooth spheres: ErgunCoeffs A 180, B 1.8
        ForchheimerDrag mac
        (
            dragDict("permeabilityModel Ergun; ErgunCoeffs { A 180; B 1.8; }"), d
        );
        close("Ergun A 180: kappa_v(0.6, 538um) = 0.4^3 d^2/(180 0.36)",
            mac.kappaV(0.6), 2.858706172839507e-10, 1e-12);
        close("Ergun A 180, B 1.8: pressure drop at w = 0.1 m/s",
            mac.pressureGradient(0.1, 0.6), 6672.948826025067, 1e-12);
        expectFatal("ErgunCoeffs with an unknown keyword stops",
            [&](){ ForchheimerDrag
            (
                dragDict("permeabilityModel Ergun; ErgunCoeffs { AA 180; }"), d
            ); },
            {"AA", "ErgunCoeffs"});

        ForchheimerDrag drag2
        (
            dragDict("permeabilityModel Ergun;"),
            dimensionedScalar("d", dimLength, 124e-6)
        );
        close("Ergun: pressure drop, phi 0.55, d 124um, w 0.05 m/s",
            drag2.pressureGradient(0.05, 0.55), 29401.493643024467, 1e-12);

        // Round trip K(grad p) and grad p(w) over 12 decades of w
        scalar maxErr = 0;
        for (int i = 0; i <= 60; ++i)
        {
            const scalar w = std::pow(10.0, -8 + 12*i/60.0);
            const scalar G = drag.pressureGradient(w, 0.6);
            maxErr = max(maxErr, mag(drag.mobility(G, 0.6)*G - w)/w);
        }
        close("Ergun: K(grad p) grad p = w, w in [1e-8, 1e4] m/s",
            maxErr, 0, 1e-12);

        // Limits: K -> 1/a (Darcy) and K -> 1/sqrt(b G) (inertia)
        close("mobility: Darcy limit 1/a", drag.mobility(1e-12, 0.6),
            1/drag.a(0.6), 1e-10);
        const scalar Gbig = 1e16;
        close("mobility: inertial limit 1/sqrt(b G)", drag.mobility(Gbig, 0.6),
            1/std::sqrt(drag.b(0.6)*Gbig), 1e-4);
        close("Re_p = rho_f w d/eta_f", drag.Rep(0.1),
            1.2*0.1*538e-6/1.8e-5, 1e-14);
    }

    // --- Bed/air blend of a cell (resistances in series) -----------------------
    close("blended mobility: alpha 1 is the bed",
        ForchheimerDrag::blendedMobility(2e-5, 3e-3, 1), 2e-5, 1e-15);
    close("blended mobility: alpha 0 is the air",
        ForchheimerDrag::blendedMobility(2e-5, 3e-3, 0), 3e-3, 1e-15);
    close("blended mobility: alpha 0.5 is the harmonic mean",
        ForchheimerDrag::blendedMobility(2e-5, 3e-3, 0.5),
        2/(1/2e-5 + 1/3e-3), 1e-14);
    close("blended mobility: alpha clipped to [0, 1] (MULES overshoot)",
        ForchheimerDrag::blendedMobility(2e-5, 3e-3, 1.001), 2e-5, 1e-15);

    // --- Darcy and constant --------------------------------------------------
    {
        ForchheimerDrag darcy(dragDict("permeabilityModel Darcy;"), d);
        check("Darcy: darcyOnly()", darcy.darcyOnly(), "false");
        expectFatal("DarcyCoeffs with B (no inertial term) stops",
            [&](){ ForchheimerDrag
            (
                dragDict("permeabilityModel Darcy; DarcyCoeffs { B 1.8; }"), d
            ); },
            {"B", "DarcyCoeffs"});
        close("Darcy: linear pressure drop at w = 0.1 m/s",
            darcy.pressureGradient(0.1, 0.6), 1.8e-5/3.430447407407408e-10*0.1,
            1e-12);
        close("Darcy: K = kappa_v/eta_f at any gradient",
            darcy.mobility(1e6, 0.6), 3.430447407407408e-10/1.8e-5, 1e-12);

        ForchheimerDrag cst
        (
            dragDict("permeabilityModel constant;"
                " constantCoeffs { kappaV 1e-10; kappaI 1e-8; }"),
            d
        );
        close("constant: pressure drop at w = 0.2 m/s", cst.pressureGradient(0.2, 0.3),
            1.8e-5/1e-10*0.2 + 1.2*538e-6/1e-8*0.04, 1e-12);
        const scalar G = 1e5;
        close("constant: K round trip",
            cst.pressureGradient(cst.mobility(G, 0.3)*G, 0.3), G, 1e-12);
    }

    // --- Bad input -----------------------------------------------------------
    expectFatal("unknown permeability model lists the valid ones",
        [&](){ ForchheimerDrag(dragDict("permeabilityModel Kozeny;"), d); },
        {"Kozeny", "permeabilityModel", "Ergun", "Darcy", "constant"});
    expectFatal("phi outside (0,1) stops the Ergun law",
        [&](){ ForchheimerDrag(dragDict("permeabilityModel Ergun;"), d)
            .kappaV(1.2); },
        {"phi", "(0, 1)"});
    expectFatal("phi = 0 stops the Ergun law",
        [&](){ ForchheimerDrag(dragDict("permeabilityModel Ergun;"), d)
            .a(0); },
        {"phi", "(0, 1)"});
    expectFatal("d <= 0 names 'd'",
        [](){ ForchheimerDrag(dragDict("permeabilityModel Ergun; d -1;")); },
        {"'d'", "(0, inf)"});
    expectFatal("negative etaF names 'etaF'",
        [](){ IStringStream is("rhoF 1.2; etaF -1; permeabilityModel Ergun;"
            " d 1e-3;"); ForchheimerDrag(dictionary(is)); },
        {"'etaF'"});
    expectFatal("constant law without kappaV names 'kappaV'",
        [&](){ ForchheimerDrag(dragDict("permeabilityModel constant;"), d); },
        {"'kappaV'"});

    return summary();
}


// ************************************************************************* //
