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
    Test-granularRheology

Description
    Unit tests of libgranularRheologyModels: mu(I) values and limits, the
    eta_max cap and floor, pressure clipping, the partially regularised law
    against plain mu(I) inside the well-posed window, the well-posed window
    against Barker et al. (2015) computed from each model's own
    coefficients (two coefficient sets, by hand), none for Newtonian, and
    bad input.

\*---------------------------------------------------------------------------*/

#include "unitTest.H"
#include "granularViscosityModel.H"
#include "checkedEntries.H"
#include "muI.H"
#include "BarkerGray.H"
#include "IStringStream.H"

using namespace Foam;
using namespace unitTest;

dictionary granularDict(const word& law, const string& extra = "")
{
    IStringStream is
    (
        "granularViscosityModel " + law + "; d 538e-6; rhoP 2500;"
        " etaMax 50; etaMin 1e-3;"
        " " + law + "Coeffs { "
        + (law == "Newtonian" ? "eta 2;" : "muS 0.4; deltaMu 0.28; I0 0.4;")
        + " }"
        + extra
    );
    return dictionary(is);
}


int main()
{
    setUp();

    // --- muI: values and limits ---------------------------------------------
    {
        autoPtr<granularViscosityModel> m =
            granularViscosityModel::New(granularDict("muI"));
        const scalar muS = 0.4, dMu = 0.28, I0 = 0.4;

        close("muI: mu(0.1) = 0.456", m->mu(0.1), 0.456, 1e-12);
        close("muI: mu(I0) = muS + dMu/2", m->mu(0.4), muS + dMu/2, 1e-12);
        close("muI: I -> 0 gives mu_s", m->mu(1e-12), muS, 1e-10);
        close("muI: I -> inf gives mu_s + dmu", m->mu(1e12), muS + dMu, 1e-10);

        // eta at gammaDot = 10/s, p = 1000 Pa, by hand
        const scalar gd = 10, p = 1000, d = 538e-6, rhoP = 2500;
        const scalar I = gd*d/std::sqrt(p/rhoP);
        const scalar mu = muS + dMu/(I0/I + 1);
        close("muI: inertial number by hand", m->I(gd, p), I, 1e-12);
        close("muI: eta = mu p/gammaDot by hand", m->eta(gd, p), mu*p/gd, 1e-12);
        close("muI: eta cap at low shear (etaMax)", m->eta(1e-6, p), 50, 1e-14);
        close("muI: eta cap at zero shear", m->eta(0, p), 50, 1e-14);
        close("muI: floor at zero pressure (etaMin)", m->eta(gd, 0), 1e-3, 1e-14);
        close("muI: negative pressure clipped to zero", m->eta(gd, -500), 1e-3, 1e-14);
        check("muI: I -> infinity at zero pressure", m->I(gd, 0) >= Foam::GREAT,
            "I(p=0) finite");

        // Barker et al. (2015) window for mu_s 0.4, mu_2 0.68, I0 0.4:
        // 0.031 < I < 1.08 (docs/physics.md)
        const Pair<scalar> w = m->wellPosedWindow();
        close("muI: well-posed window lower end 0.031", w.first(), 0.031, 0.02);
        close("muI: well-posed window upper end 1.08", w.second(), 1.08, 0.02);
        close("muI: window lower end = the root by hand 0.030677832304737",
            w.first(), 0.030677832304737, 1e-9);
        close("muI: window upper end = the root by hand 1.0778630471071",
            w.second(), 1.0778630471071, 1e-9);
        check("muI: ill-posed at I = 1e-3 and I = 3",
            m->illPosed(1e-3) && m->illPosed(3.0), "not flagged");
        check("muI: well-posed at I = 0.1", !m->illPosed(0.1), "flagged");
    }

    // --- The window comes from the model's own coefficients -----------------
    // With t = I/(I0 + I): mu = muS + dMu t and I mu' = dMu t (1 - t), so
    // mu^2 times the discriminant, 4 s^2 - 4 mu s + mu^2 (mu - s/2)^2 with
    // s = dMu t (1 - t), is a polynomial of degree 6 in t.  Its two roots in
    // (0, 1), mapped back by I = I0 t/(1 - t), are the window's ends:
    //   muS 0.4,  dMu 0.28, I0 0.4:   I = 0.030677832304737, 1.0778630471071
    //   muS 0.38, dMu 0.26, I0 0.279 (Jop et al. 2006, glass beads):
    //                                 I = 0.019127995222828, 0.86337539598236
    // (numpy polyroots, refined by bisection of the discriminant in I)
    {
        const string jop("muS 0.38; deltaMu 0.26; I0 0.279;");
        for (const word law : {"muI", "BarkerGray"})
        {
            IStringStream is
            (
                "granularViscosityModel " + law + "; d 538e-6; rhoP 2500;"
                " etaMax 50; " + law + "Coeffs { " + jop + " }"
            );
            autoPtr<granularViscosityModel> m =
                granularViscosityModel::New(dictionary(is));
            const Pair<scalar> w = m->wellPosedWindow();
            close(law + ": window of muS 0.38, dMu 0.26, I0 0.279, lower end",
                w.first(), 0.019127995222828, 1e-9);
            close(law + ": window of muS 0.38, dMu 0.26, I0 0.279, upper end",
                w.second(), 0.86337539598236, 1e-9);
            check(law + ": illPosed follows the model's window (0.025 well"
                " posed, 0.015 and 0.95 ill-posed; 0.4/0.28/0.4 would not)",
                !m->illPosed(0.025) && m->illPosed(0.015) && m->illPosed(0.95)
             && m->hasWellPosednessLaw(), "wrong flags");
        }
        autoPtr<granularViscosityModel> bg = granularViscosityModel::New
        (
            granularDict("BarkerGray")
        );
        close("BarkerGray: I_N defaults to its own window's lower end",
            refCast<const granularViscosityModels::BarkerGray>(bg()).IN(),
            0.030677832304737, 1e-9);

        // Independently of the library's discriminant: I mu'/mu from the
        // law's mu() by central differences changes the sign of the
        // criterion at the ends of the window
        IStringStream is
        (
            "granularViscosityModel muI; d 538e-6; rhoP 2500; etaMax 50;"
            " muICoeffs { " + jop + " }"
        );
        autoPtr<granularViscosityModel> m =
            granularViscosityModel::New(dictionary(is));
        auto crit = [&](scalar I)
        {
            const scalar h = 1e-6*I;
            const scalar mu = m->mu(I);
            const scalar nu = I*(m->mu(I + h) - m->mu(I - h))/(2*h)/mu;
            return 4*nu*nu - 4*nu + mu*mu*sqr(1 - nu/2);
        };
        check("muI: criterion from mu() by differences > 0 just outside,"
            " < 0 just inside both ends",
            crit(0.019127995222828*0.999) > 0
         && crit(0.019127995222828*1.001) < 0
         && crit(0.86337539598236*0.999) < 0
         && crit(0.86337539598236*1.001) > 0, "no sign change");
    }

    // --- BarkerGray: equals mu(I) in the window, regular below --------------
    {
        autoPtr<granularViscosityModel> plain =
            granularViscosityModel::New(granularDict("muI"));
        autoPtr<granularViscosityModel> reg =
            granularViscosityModel::New(granularDict("BarkerGray"));
        const Pair<scalar> w = plain->wellPosedWindow();

        scalar maxDiff = 0;
        for (int i = 0; i <= 50; ++i)
        {
            const scalar I = w.first()*std::pow(w.second()/w.first(), i/50.0);
            maxDiff = max(maxDiff, mag(reg->mu(I) - plain->mu(I)));
        }
        close("BarkerGray: equals mu(I) inside the well-posed window",
            maxDiff, 0, 1e-14);

        const auto& bg =
            refCast<const granularViscosityModels::BarkerGray>(reg());
        const scalar IN = bg.IN(), h = 1e-7*IN;
        close("BarkerGray: continuous at I_N",
            reg->mu(IN*(1 - 1e-12)), plain->mu(IN), 1e-9);
        const scalar dPlain = (plain->mu(IN + h) - plain->mu(IN))/h;
        const scalar dReg = (reg->mu(IN) - reg->mu(IN - h))/h;
        close("BarkerGray: slope continuous at I_N", dReg, dPlain, 1e-4);
        check("BarkerGray: mu -> 0 as I -> 0 (no yield stress)",
            reg->mu(1e-300) < 0.1 && reg->mu(1e-300) > 0, "mu(1e-300) not small");
        bool monotone = true;
        for (int i = 0; i < 100; ++i)
        {
            const scalar I1 = IN*std::pow(10.0, -8 + 8*i/100.0);
            const scalar I2 = IN*std::pow(10.0, -8 + 8*(i + 1)/100.0);
            monotone = monotone && reg->mu(I2) > reg->mu(I1);
        }
        check("BarkerGray: mu increasing below I_N", monotone, "not monotone");
    }

    // --- Newtonian ------------------------------------------------------------
    {
        autoPtr<granularViscosityModel> m =
            granularViscosityModel::New(granularDict("Newtonian"));
        close("Newtonian: constant eta", m->eta(123, 456), 2, 1e-15);
        check("Newtonian: no mu(I), never flagged ill-posed",
            !m->hasWellPosednessLaw() && !m->illPosed(1e-6)
         && !m->illPosed(0.1) && !m->illPosed(100), "flagged");
        expectFatal("Newtonian: wellPosedWindow() does not apply",
            [&](){ m->wellPosedWindow(); },
            {"Newtonian", "has no mu(I)", "does not apply"});
    }

    // --- Bad input -----------------------------------------------------------
    expectFatal("unknown law lists the valid ones",
        [](){ granularViscosityModel::New(granularDict("muX")); },
        {"muX", "granularViscosityModel", "muI", "BarkerGray", "Newtonian"});
    expectFatal("negative d names 'd' and the range",
        [](){ IStringStream is("granularViscosityModel muI; d -1e-3;"
            " rhoP 2500; etaMax 50; muICoeffs { muS 0.4; deltaMu 0.28;"
            " I0 0.4; }"); granularViscosityModel::New(dictionary(is)); },
        {"'d'", "(0, inf)"});
    expectFatal("missing etaMax names the keyword",
        [](){ IStringStream is("granularViscosityModel muI; d 1e-3;"
            " rhoP 2500; muICoeffs { muS 0.4; deltaMu 0.28; I0 0.4; }");
            granularViscosityModel::New(dictionary(is)); },
        {"'etaMax'"});
    expectFatal("missing I0 names the keyword",
        [](){ IStringStream is("granularViscosityModel muI; d 1e-3;"
            " rhoP 2500; etaMax 10; muICoeffs { muS 0.4; deltaMu 0.28; }");
            granularViscosityModel::New(dictionary(is)); },
        {"'I0'", "muICoeffs"});
    expectFatal("wrong dimensions of d are refused",
        [](){ IStringStream is("granularViscosityModel muI;"
            " d [1 0 0 0 0 0 0] 1e-3; rhoP 2500; etaMax 10;"
            " muICoeffs { muS 0.4; deltaMu 0.28; I0 0.4; }");
            granularViscosityModel::New(dictionary(is)); },
        {"imensions"});
    expectFatal("a word for d is refused as not a number",
        [](){ IStringStream is("granularViscosityModel muI; d abc;"
            " rhoP 2500; etaMax 10;"
            " muICoeffs { muS 0.4; deltaMu 0.28; I0 0.4; }");
            granularViscosityModel::New(dictionary(is)); },
        {"'d'", "not a number", "abc"});
    expectFatal("an unknown coefficient names the nearest valid one",
        [](){ IStringStream is("granularViscosityModel muI; d 1e-3;"
            " rhoP 2500; etaMax 10;"
            " muICoeffs { muS 0.4; deltaMu 0.28; I0 0.4; I00 1; }");
            granularViscosityModel::New(dictionary(is)); },
        {"'I00'", "did you mean 'I0'"});
    expectFatal("a misspelt muICoeffs is named",
        [](){ IStringStream is("granularViscosityModel muI; d 1e-3;"
            " rhoP 2500; etaMax 10;"
            " muICoefs { muS 0.4; deltaMu 0.28; I0 0.4; }");
            granularViscosityModel::New(dictionary(is)); },
        {"muICoefs", "did you mean 'muICoeffs'"});
    {
        const wordList k(granularViscosityModel::New(granularDict("muI"))
            ->keywords());
        check("keywords(): the library's top-level names and muICoeffs",
            k.found("etaMin") && k.found("muICoeffs") && k.found("d")
         && !k.found("muS"), "wrong list");
        check("nearest(): etaMn -> etaMin, wallFricton -> wallFriction",
            checkedEntries::nearest("etaMn", k) == "etaMin"
         && checkedEntries::nearest("wallFricton",
                wordList({"phib", "wallFriction"})) == "wallFriction"
         && checkedEntries::nearest("zzzzzz", k).empty(),
            "wrong suggestion");
    }

    return summary();
}


// ************************************************************************* //
