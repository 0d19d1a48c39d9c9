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

\*---------------------------------------------------------------------------*/

#include "orificeMassFlow.H"
#include "OFstream.H"
#include "SortableList.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- Least-squares slope of y against x over [a, b)
Foam::scalar slope
(
    const Foam::UList<Foam::scalar>& x,
    const Foam::UList<Foam::scalar>& y,
    const Foam::label a,
    const Foam::label b
)
{
    using namespace Foam;

    const label n = b - a;
    if (n < 2)
    {
        return 0;
    }

    scalar xm = 0, ym = 0;
    for (label i = a; i < b; ++i)
    {
        xm += x[i];
        ym += y[i];
    }
    xm /= n;
    ym /= n;

    scalar sxy = 0, sxx = 0;
    for (label i = a; i < b; ++i)
    {
        sxy += (x[i] - xm)*(y[i] - ym);
        sxx += sqr(x[i] - xm);
    }

    return sxx > VSMALL ? sxy/sxx : 0;
}


Foam::scalar median(Foam::scalarList v)
{
    using namespace Foam;

    if (v.empty())
    {
        return 0;
    }

    Foam::sort(v);
    const label n = v.size();

    return (n % 2) ? v[n/2] : 0.5*(v[n/2 - 1] + v[n/2]);
}

} // End anonymous namespace


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::functionObjects::orificeMassFlow::steadyWindow
Foam::functionObjects::orificeMassFlow::findSteadyWindow() const
{
    steadyWindow w{false, 0, 0, 0, 0, 0, 0, 0, 0};

    const label n = tHist_.size();
    if (n < 5)
    {
        return w;
    }

    // Flow period: first to last sample above a quarter of max Q_i (a
    // lower threshold lets the trickle from stagnant corners after the
    // discharge dominate the median)
    const scalar Qmax = max(QHist_);
    if (Qmax <= 0)
    {
        return w;
    }

    label first = -1, last = -1;
    for (label i = 0; i < n; ++i)
    {
        if (QHist_[i] > 0.25*Qmax)
        {
            if (first < 0)
            {
                first = i;
            }
            last = i;
        }
    }

    const label nP = last - first + 1;
    if (nP < 5)
    {
        return w;
    }

    w.QMedian = median(SubList<scalar>(QHist_, nP, first));

    // Running mean over a time window of steadyAveraging of the period
    const scalar halfWidth =
        0.5*steadyAveraging_*(tHist_[last] - tHist_[first]);

    boolList steady(n, false);
    label lo = first, hi = first;
    scalar runSum = 0;

    for (label i = first; i <= last; ++i)
    {
        while (hi <= last && tHist_[hi] <= tHist_[i] + halfWidth)
        {
            runSum += QHist_[hi];
            ++hi;
        }
        while (tHist_[lo] < tHist_[i] - halfWidth)
        {
            runSum -= QHist_[lo];
            ++lo;
        }

        const scalar mean = runSum/(hi - lo);

        steady[i] = mag(mean - w.QMedian) <= steadyTolerance_*w.QMedian;
    }

    // Longest contiguous run of steady samples
    label bestA = -1, bestB = -1;
    for (label i = first; i <= last; )
    {
        if (!steady[i])
        {
            ++i;
            continue;
        }

        label j = i;
        while (j <= last && steady[j])
        {
            ++j;
        }
        if (j - i > bestB - bestA)
        {
            bestA = i;
            bestB = j;
        }
        i = j;
    }

    if (bestA < 0 || bestB - bestA < 5)
    {
        return w;
    }

    const label a = bestA, b = bestB;
    const label m = (a + b)/2;

    w.found = true;
    w.nSamples = b - a;
    w.tStart = tHist_[a];
    w.tEnd = tHist_[b - 1];
    w.Q = slope(tHist_, mHist_, a, b);

    scalar s = 0, s2 = 0;
    for (label i = a; i < b; ++i)
    {
        s += QHist_[i];
        s2 += sqr(QHist_[i]);
    }
    w.QMean = s/w.nSamples;
    w.QStd = sqrt(max(s2/w.nSamples - sqr(w.QMean), scalar(0)));

    const scalar Q1 = slope(tHist_, mHist_, a, m);
    const scalar Q2 = slope(tHist_, mHist_, m, b);
    w.halvesDiff = mag(w.Q) > VSMALL ? (Q2 - Q1)/w.Q : 0;

    return w;
}


void Foam::functionObjects::orificeMassFlow::reportSteady()
{
    const steadyWindow w(findSteadyWindow());

    const bool haveModel = model_.valid();
    siloFlowModel::result r{};
    if (haveModel)
    {
        r = model_->solve(Qair_);
    }
    const scalar modelDiff =
        (haveModel && w.found && r.Q > 0) ? (w.Q - r.Q)/r.Q : 0;

    Info<< type() << " " << name() << " steady discharge:" << nl;

    if (w.found)
    {
        Info<< "    window          " << w.tStart << " to " << w.tEnd
            << " s (" << w.nSamples << " samples)" << nl
            << "    Q               " << w.Q
            << " kg/s (slope of discharged mass)" << nl
            << "    mean Qi         " << w.QMean << " kg/s, std "
            << w.QStd << " kg/s" << nl
            << "    halves          " << w.halvesDiff
            << " (relative difference of the slopes)" << nl
            << "    median Qi       " << w.QMedian << " kg/s" << nl;
    }
    else
    {
        Info<< "    no steady window: no run of at least 5 samples whose"
            << " running mean of Qi stays within " << steadyTolerance_
            << " of the median over the positive-flow period ("
            << tHist_.size() << " samples)" << nl;
    }

    if (haveModel)
    {
        Info<< "    analytical      " << model_->silo() << ", Qair = "
            << Qair_ << " m3/s: Q = " << r.Q << " kg/s ("
            << siloFlowModel::regime(r).c_str() << ")" << nl;
        if (w.found)
        {
            Info<< "    simulated/model " << w.Q << " vs " << r.Q
                << " kg/s, relative difference " << modelDiff << nl;
        }
    }
    Info<< endl;

    setResult("steadyFound", label(w.found));
    if (w.found)
    {
        setResult("Q", w.Q);
        setResult("QMean", w.QMean);
        setResult("QStd", w.QStd);
        setResult("QHalvesDiff", w.halvesDiff);
        setResult("tStart", w.tStart);
        setResult("tEnd", w.tEnd);
    }
    if (haveModel)
    {
        setResult("QModel", r.Q);
        if (w.found)
        {
            setResult("QModelDiff", modelDiff);
        }
    }

    if (!Pstream::master() || !writeToFile())
    {
        return;
    }

    const scalar tFile =
        useUserTime_ ? time_.timeToUserTime(fileStartTime_) : fileStartTime_;

    OFstream os(baseFileDir()/prefix_/Time::timeName(tFile)/"steadyFlow.dat");
    os.precision(writePrecision_);

    os  << "# Steady discharge window of " << name() << " at time "
        << time_.timeName() << nl
        << "# running mean over " << steadyAveraging_
        << " of the flow period within " << steadyTolerance_
        << " of the median Qi" << nl
        << "found           " << (w.found ? "yes" : "no") << nl
        << "samples         " << tHist_.size() << nl;

    if (w.found)
    {
        os  << "tStart          " << w.tStart << "  // s" << nl
            << "tEnd            " << w.tEnd << "  // s" << nl
            << "nWindow         " << w.nSamples << nl
            << "Q               " << w.Q << "  // kg/s, LSQ slope" << nl
            << "QMean           " << w.QMean << "  // kg/s" << nl
            << "QStd            " << w.QStd << "  // kg/s" << nl
            << "QHalvesDiff     " << w.halvesDiff << nl
            << "QMedian         " << w.QMedian << "  // kg/s" << nl;
    }

    if (haveModel)
    {
        os  << "model           " << model_->silo() << nl
            << "Qair            " << Qair_ << "  // m3/s" << nl
            << "QModel          " << r.Q << "  // kg/s" << nl
            << "Q0Model         " << r.Q0 << "  // kg/s" << nl;
        if (w.found)
        {
            os  << "QModelDiff      " << modelDiff
                << "  // (Q - QModel)/QModel" << nl;
        }
    }
}


// ************************************************************************* //
