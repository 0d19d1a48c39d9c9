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
    Test-granularMixture

Description
    Unit tests of libgranularMixture on small in-memory box meshes
    (tests/unit/include/testMesh.H):

    - quasi2DWallFriction (Eq. 14 of Zhou et al. 2019): the implicit
      coefficient against the analytic 2 muW p/(W |u|) in the grains
      (to uSmall/|u|, 1e-5 here, and to 1e-14 with uSmall), zero in the air
      and where p < 0, the matrix is purely diagonal with diag = S V >= 0
      and no explicit source (implicit, braking), inactive without the
      sub-dictionary, bad input with the file, keyword and range;
    - granularHydrostatics: p = rho_b |g| (h_s - z) in a column at rest
      with rho_b = phib rhoP (1e-12), its slope rho_b g (not rho_p g), the
      half-cell offset against the true fill height, the alpha weighting,
      gravity along another axis, no grains at all.

\*---------------------------------------------------------------------------*/

#include "unitTest.H"
#include "testMesh.H"
#include "quasi2DWallFriction.H"
#include "granularHydrostatics.H"
#include "mixtureDensity.H"
#include "IStringStream.H"
#include "zeroGradientFvPatchFields.H"

using namespace Foam;
using namespace unitTest;

dictionary dictOf(const string& s)
{
    IStringStream is(s);
    return dictionary(is);
}

template<class Type>
tmp<GeometricField<Type, fvPatchField, volMesh>> field
(
    const fvMesh& mesh,
    const word& name,
    const dimensionSet& dims
)
{
    return tmp<GeometricField<Type, fvPatchField, volMesh>>::New
    (
        IOobject(name, mesh.time().timeName(), mesh,
            IOobject::NO_READ, IOobject::NO_WRITE, false),
        mesh,
        dimensioned<Type>(dims, Zero),
        zeroGradientFvPatchField<Type>::typeName
    );
}


int main()
{
    setUp();

    autoPtr<Time> runTimePtr(testTime());
    const Time& runTime = runTimePtr();

    // --- quasi2DWallFriction ------------------------------------------------
    {
        // Column of 10 cells, dz = 1 cm: grains in cells 0-5, a mixed cell
        // 6 (alpha 0.4), air in 7-9; p > 0 except in cell 2 (p < 0)
        autoPtr<fvMesh> meshPtr
        (
            boxMesh(runTime, 1, 1, 10, vector(0.01, 0.01, 0.1))
        );
        const fvMesh& mesh = meshPtr();
        volScalarField alpha(field<scalar>(mesh, "alpha", dimless));
        volScalarField p(field<scalar>(mesh, "p", dimPressure));
        volVectorField U(field<vector>(mesh, "U", dimVelocity));
        forAll(alpha, i)
        {
            alpha[i] = i <= 5 ? 1 : (i == 6 ? 0.4 : 0);
            p[i] = (i == 2) ? -30 : 1000 + 50*i;
            U[i] = vector(0.1 + 0.01*i, -0.05, 0.02*(i - 4));
        }

        const scalar W = 3.5e-3, muW = 0.1, uSmall = 1e-6;
        const quasi2DWallFriction wf
        (
            dictOf("phib 0.6; wallFriction { W 3.5e-3; muW 0.1; }")
        );
        check("wallFriction: active with the sub-dictionary", wf.active(),
            "inactive");
        close("wallFriction: W read", wf.W().value(), W, 1e-15);
        close("wallFriction: muW read", wf.muW().value(), muW, 1e-15);
        check("wallFriction: dimensions of W and muW",
            wf.W().dimensions() == dimLength && wf.muW().dimensions() == dimless,
            "wrong dimensions");

        const volScalarField S(wf.coeff(alpha, p, U));
        check("wallFriction: coefficient in kg/m3/s",
            S.dimensions() == dimDensity/dimTime, "wrong dimensions");

        scalar errA = 0, errU = 0, maxAir = 0;
        forAll(S, i)
        {
            const scalar pc = max(p[i], scalar(0));
            const scalar analytic = alpha[i]*2*muW*pc/(W*mag(U[i]));
            const scalar withSmall =
                alpha[i]*2*muW*pc/(W*(mag(U[i]) + uSmall));
            if (analytic > 0)
            {
                errA = max(errA, mag(S[i] - analytic)/analytic);
                errU = max(errU, mag(S[i] - withSmall)/withSmall);
            }
            if (alpha[i] == 0) { maxAir = max(maxAir, mag(S[i])); }
        }
        close("wallFriction: S = 2 muW p/(W |u|) in the grains (to uSmall/|u|)",
            errA, 0, 1e-5);
        close("wallFriction: S = 2 muW p/(W (|u| + uSmall)) to round-off",
            errU, 0, 1e-14);
        close("wallFriction: S by hand in cell 0 (p 1000 Pa, |u| 0.1217 m/s)",
            S[0], 2*0.1*1000/(3.5e-3*(std::sqrt(0.01 + 0.0025 + 0.0064)
          + 1e-6)), 1e-14);
        close("wallFriction: mixed cell carries alpha S",
            S[6], 0.4*2*muW*p[6]/(W*(mag(U[6]) + uSmall)), 1e-14);
        check("wallFriction: zero in the air (alpha = 0)", maxAir == 0,
            "max |S| in the air " + std::to_string(maxAir));
        check("wallFriction: zero where p < 0 (p clipped)", S[2] == 0,
            "S = " + std::to_string(S[2]));
        scalar minS = GREAT;
        forAll(S, i) { minS = min(minS, S[i]); }
        check("wallFriction: S >= 0 everywhere", minS >= 0,
            "min S " + std::to_string(minS));

        // The matrix: diagonal S V, nothing explicit, no neighbours
        tmp<fvVectorMatrix> tM(wf.Sp(alpha, p, U));
        const fvVectorMatrix& M = tM();
        scalar errD = 0, maxSource = 0;
        forAll(S, i)
        {
            errD = max(errD, mag(M.diag()[i] - S[i]*mesh.V()[i]));
            maxSource = max(maxSource, mag(M.source()[i]));
        }
        close("wallFriction: matrix diagonal = S V (implicit)",
            errD/(max(S).value()*mesh.V()[0]), 0, 1e-14);
        check("wallFriction: no explicit source", maxSource == 0,
            "max |source| " + std::to_string(maxSource));
        check("wallFriction: no off-diagonal coefficients",
            !M.hasUpper() && !M.hasLower(), "has neighbours");
        check("wallFriction: dimensions of the matrix (force)",
            M.dimensions() == dimForce, "wrong dimensions");
        // On the left-hand side, the force is -S U: it brakes the flow
        scalar maxPower = -GREAT;
        forAll(S, i)
        {
            if (S[i] > 0)
            {
                maxPower = max(maxPower, -(M.diag()[i]*U[i]) & U[i]);
            }
        }
        check("wallFriction: the force -S U V opposes U wherever S > 0",
            maxPower < 0, "power " + std::to_string(maxPower));

        // Without the sub-dictionary: off, and zero if used anyway
        const quasi2DWallFriction none(dictOf("phib 0.6;"));
        check("wallFriction: off without the sub-dictionary",
            !none.active() && max(none.coeff(alpha, p, U)).value() == 0,
            "active or non-zero");
        const quasi2DWallFriction zeroMu
        (
            dictOf("wallFriction { W 3.5e-3; muW 0; }")
        );
        check("wallFriction: muW 0 gives S = 0",
            max(zeroMu.coeff(alpha, p, U)).value() == 0, "non-zero");
        check("wallFriction: coefficient names W, muW",
            quasi2DWallFriction::coeffNames() == wordList({"W", "muW"})
         && quasi2DWallFriction::dictName() == "wallFriction", "wrong names");

        // Bad input
        expectFatal("wallFriction: negative W names 'W' and the range",
            [](){ quasi2DWallFriction(dictOf(
                "wallFriction { W -3.5e-3; muW 0.1; }")); },
            {"'W'", "(0, inf)", "wallFriction"});
        expectFatal("wallFriction: negative muW names 'muW' and the range",
            [](){ quasi2DWallFriction(dictOf(
                "wallFriction { W 3.5e-3; muW -0.1; }")); },
            {"'muW'", "[0, inf)"});
        expectFatal("wallFriction: W with the wrong dimensions",
            [](){ quasi2DWallFriction(dictOf(
                "wallFriction { W [0 0 1 0 0 0 0] 3.5e-3; muW 0.1; }")); },
            {"'W'", "imensions"});
        expectFatal("wallFriction: misspelt muw names muW",
            [](){ quasi2DWallFriction(dictOf(
                "wallFriction { W 3.5e-3; muw 0.1; }")); },
            {"'muW'", "did you mean 'muW'"});
        expectFatal("wallFriction: a word for W is not a number",
            [](){ quasi2DWallFriction(dictOf(
                "wallFriction { W abc; muW 0.1; }")); },
            {"'W'", "not a number"});
    }

    // --- granularHydrostatics -----------------------------------------------
    {
        // Column of 20 cells, dz = 1 cm; grains (alpha 1) below H = 12 cm
        const label nz = 20;
        const scalar dz = 0.01, H = 0.12;
        autoPtr<fvMesh> meshPtr
        (
            boxMesh(runTime, 1, 1, nz, vector(0.01, 0.01, nz*dz))
        );
        const fvMesh& mesh = meshPtr();
        const scalarField z(mesh.C().primitiveField().component(vector::Z));
        volScalarField alpha(field<scalar>(mesh, "alpha", dimless));
        volScalarField p(field<scalar>(mesh, "p", dimPressure));
        forAll(alpha, i) { alpha[i] = z[i] < H ? 1 : 0; }

        const scalar phib = 0.6, rhoP = 2500, g0 = 9.81;
        const dimensionedScalar rhoG("rhoG", dimDensity, phib*rhoP);
        const dimensionedVector g("g", dimAcceleration, vector(0, 0, -g0));

        const scalar hs = granularHydrostatics::pressure(p, alpha, g, rhoG);
        close("hydrostatic: fill height = top granular cell centre 0.115 m",
            hs, H - dz/2, 1e-14);
        close("hydrostatic: fillHeight() alone",
            granularHydrostatics::fillHeight(alpha, g.value()), H - dz/2,
            1e-14);

        const scalar pBase = phib*rhoP*g0*(hs - z[0]);
        scalar err = 0, errH = 0, maxAir = 0;
        forAll(p, i)
        {
            if (alpha[i] > 0)
            {
                // p = rho_b g (h_s - z), and against the fill height H it
                // is lower by rho_b g dz/2 in every granular cell
                err = max(err, mag(p[i] - phib*rhoP*g0*(hs - z[i])));
                errH = max(errH,
                    mag((phib*rhoP*g0*(H - z[i]) - p[i]) - phib*rhoP*g0*dz/2));
            }
            else
            {
                maxAir = max(maxAir, mag(p[i]));
            }
        }
        close("hydrostatic: p = phib rhoP g (h_s - z) in the grains",
            err/pBase, 0, 1e-12);
        close("hydrostatic: p = phib rhoP g (H - z) - phib rhoP g dz/2",
            errH/pBase, 0, 1e-12);
        close("hydrostatic: p at the bottom cell by hand (1500 x 9.81 x 0.11)",
            p[0], 1500*9.81*0.11, 1e-12);
        check("hydrostatic: p = 0 in the air", maxAir == 0,
            "max |p| in the air " + std::to_string(maxAir));
        close("hydrostatic: slope dp/dz = -phib rhoP g (bulk, not grain, "
            "density)", (p[1] - p[0])/(z[1] - z[0]), -phib*rhoP*g0, 1e-10);
        check("hydrostatic: boundary values follow (zeroGradient)",
            p.boundaryField()[0].size() > 0
         && mag(p.boundaryField()[0][0] - p[mesh.faceOwner()
                [mesh.boundaryMesh()[0].start()]]) == 0,
            "boundary not corrected");

        // A mixed cell below h_s carries alpha p; unweighted it does not
        volScalarField alphaMixed(alpha);
        alphaMixed[5] = 0.3;
        volScalarField pw(field<scalar>(mesh, "pw", dimPressure));
        volScalarField pu(field<scalar>(mesh, "pu", dimPressure));
        granularHydrostatics::pressure(pw, alphaMixed, g, rhoG);
        granularHydrostatics::pressure(pu, alphaMixed, g, rhoG, false);
        close("hydrostatic: mixed cell p = alpha rho_b g (h_s - z)",
            pw[5], 0.3*phib*rhoP*g0*(hs - z[5]), 1e-12);
        close("hydrostatic: unweighted p = rho_b g (h_s - z) in it",
            pu[5], phib*rhoP*g0*(hs - z[5]), 1e-12);

        // No grains: h_s = -GREAT, p = 0
        volScalarField alpha0(field<scalar>(mesh, "alpha0", dimless));
        volScalarField p0(field<scalar>(mesh, "p0", dimPressure));
        const scalar hs0 = granularHydrostatics::pressure(p0, alpha0, g, rhoG);
        check("hydrostatic: no grains gives h_s = -GREAT and p = 0",
            hs0 <= -GREAT && max(mag(p0)).value() == 0, "non-zero");

        expectFatal("hydrostatic: a p that is not a pressure is refused",
            [&](){ volScalarField q(field<scalar>(mesh, "q", dimless));
                granularHydrostatics::pressure(q, alpha, g, rhoG); },
            {"Expected p [Pa]"});
    }
    {
        // Gravity along -x on a row of 20 cells: h = x
        autoPtr<fvMesh> meshPtr
        (
            boxMesh(runTime, 20, 1, 1, vector(0.2, 0.01, 0.01))
        );
        const fvMesh& mesh = meshPtr();
        const scalarField x(mesh.C().primitiveField().component(vector::X));
        volScalarField alpha(field<scalar>(mesh, "alpha", dimless));
        volScalarField p(field<scalar>(mesh, "p", dimPressure));
        forAll(alpha, i) { alpha[i] = x[i] < 0.05 ? 1 : 0; }
        const dimensionedScalar rhoG("rhoG", dimDensity, 1550);
        const dimensionedVector g("g", dimAcceleration, vector(-9.81, 0, 0));
        const scalar hs = granularHydrostatics::pressure(p, alpha, g, rhoG);
        close("hydrostatic: g along -x, fill height 0.045 m", hs, 0.045,
            1e-14);
        close("hydrostatic: g along -x, p at x = 0.005 m",
            p[0], 1550*9.81*0.04, 1e-12);
    }

    {
        // Mixture density and mass flux (mixtureDensity.H) by hand
        autoPtr<fvMesh> meshPtr
        (
            boxMesh(runTime, 4, 1, 1, vector(0.04, 0.01, 0.01))
        );
        const fvMesh& mesh = meshPtr();
        volScalarField alpha(field<scalar>(mesh, "alpha", dimless));
        volScalarField c(field<scalar>(mesh, "c", dimless));
        const scalar a[4] = {1, 0, 0.25, 0.5};
        forAll(alpha, i) { alpha[i] = a[i]; c[i] = 0.45*a[i]; }
        const volScalarField alpha2(1 - alpha);
        const dimensionedScalar rhoP("rhoP", dimDensity, 2500);
        const dimensionedScalar rhoG("rhoG", dimDensity, 0.6*2500);
        const dimensionedScalar rhoF("rhoF", dimDensity, 1.2);
        const volScalarField r2(mixtureDensity::twoRegion(alpha, alpha2, rhoG, rhoF));
        const volScalarField rc(mixtureDensity::fromSolidFraction(c, rhoP, rhoF));
        close("mixture: grains only, rho = phib rho_p", r2[0], 1500, 1e-14);
        close("mixture: air only, rho = rho_f", r2[1], 1.2, 1e-14);
        close("mixture: alpha 0.25, rho = 0.25 rho_g + 0.75 rho_f",
            r2[2], 0.25*1500 + 0.75*1.2, 1e-14);
        close("mixture: solid fraction 0.225, rho = 0.225 rho_p + 0.775 rho_f",
            rc[3], 0.225*2500 + 0.775*1.2, 1e-14);
        close("mixture: packing 0.45 in a full cell, rho = 0.45 rho_p + 0.55 rho_f",
            rc[0], 0.45*2500 + 0.55*1.2, 1e-14);
        check("mixture: density dimensions", r2.dimensions() == dimDensity
            && rc.dimensions() == dimDensity, "wrong dimensions");
        const surfaceScalarField phi
        (
            IOobject("phi", runTime.timeName(), mesh),
            mesh, dimensionedScalar("phi", dimVolume/dimTime, 2e-6)
        );
        const surfaceScalarField solid(0.3*phi);
        const surfaceScalarField mf(mixtureDensity::massFlux(solid, phi, rhoP, rhoF));
        close("mixture: mass flux = solid (rho_p - rho_f) + phi rho_f",
            mf[0], 0.3*2e-6*(2500 - 1.2) + 2e-6*1.2, 1e-14);
        check("mixture: mass flux dimensions", mf.dimensions() == dimMass/dimTime,
            "wrong dimensions");
    }

    return summary();
}


// ************************************************************************* //
