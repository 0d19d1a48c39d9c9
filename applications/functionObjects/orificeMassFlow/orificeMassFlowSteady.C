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


//- Mean and standard deviation of v over [a, b)
void meanStd
(
    const Foam::UList<Foam::scalar>& v,
    const Foam::label a,
    const Foam::label b,
    Foam::scalar& mean,
    Foam::scalar& stdDev
)
{
    using namespace Foam;

    scalar s = 0, s2 = 0;
    for (label i = a; i < b; ++i)
    {
        s += v[i];
        s2 += sqr(v[i]);
    }
    const label n = b - a;
    mean = s/n;
    stdDev = Foam::sqrt(Foam::max(s2/n - Foam::sqr(mean), scalar(0)));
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

    meanStd(QHist_, a, b, w.QMean, w.QStd);

    const scalar Q1 = slope(tHist_, mHist_, a, m);
    const scalar Q2 = slope(tHist_, mHist_, m, b);
    w.halvesDiff = mag(w.Q) > VSMALL ? (Q2 - Q1)/w.Q : 0;

    return w;
}


Foam::functionObjects::orificeMassFlow::stopWindow
Foam::functionObjects::orificeMassFlow::findStopWindow() const
{
    stopWindow w{false, false, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};

    const label n = tHist_.size();

    // First sample considered: all, or this run's (a continued run whose
    // conditions changed)
    label i0 = 0;
    if (stopRestartWindow_)
    {
        while (i0 < n && tHist_[i0] < runStartTime_ - SMALL)
        {
            ++i0;
        }
    }
    if (n - i0 < 10)
    {
        return w;
    }

    scalar Qmax = 0;
    for (label i = i0; i < n; ++i)
    {
        Qmax = max(Qmax, QHist_[i]);
    }
    if (Qmax <= 0)
    {
        return w;
    }

    // Start of the flow: the first sample above a quarter of max Q_i
    label first = i0;
    while (first < n && QHist_[first] <= 0.25*Qmax)
    {
        ++first;
    }

    // Window: the second half of the flow so far, at least minWindow
    const scalar tFlow = tHist_[first];
    const scalar tNow = tHist_[n - 1];
    const scalar length = max(stopMinWindow_, 0.5*(tNow - tFlow));
    const scalar tA = tNow - length;

    if (tA < tFlow - SMALL)
    {
        return w;
    }

    // First sample at or after time t
    auto from = [&](const scalar t, label i)
    {
        while (i < n && tHist_[i] < t)
        {
            ++i;
        }
        return i;
    };

    const label a = from(tA, first);
    const label b1 = from(tA + length/3, a);
    const label b2 = from(tA + 2*length/3, b1);
    const label m = from(tA + 0.5*length, a);
    const label b = n;

    // At least 10 samples per third: fewer let noise agree by chance
    if (b1 - a < 10 || b2 - b1 < 10 || b - b2 < 10)
    {
        return w;
    }

    // Thirds rather than halves: a maximum of Q_i in the middle of the
    // window gives equal halves (a draining tank did), not equal thirds
    w.valid = true;
    w.nSamples = b - a;
    w.tStart = tHist_[a];
    w.tEnd = tNow;
    w.Q = slope(tHist_, mHist_, a, b);
    w.Q1 = slope(tHist_, mHist_, a, b1);
    w.Q2 = slope(tHist_, mHist_, b1, b2);
    w.Q3 = slope(tHist_, mHist_, b2, b);
    w.spread =
        w.Q > VSMALL
      ? (max(w.Q1, max(w.Q2, w.Q3)) - min(w.Q1, min(w.Q2, w.Q3)))/w.Q
      : GREAT;
    w.halvesDiff =
        w.Q > VSMALL
      ? (slope(tHist_, mHist_, m, b) - slope(tHist_, mHist_, a, m))/w.Q
      : 0;
    w.steady = w.Q > VSMALL && w.spread <= stopTolerance_;

    meanStd(QHist_, a, b, w.QMean, w.QStd);

    return w;
}


void Foam::functionObjects::orificeMassFlow::checkStop()
{
    if (!stopEnabled_ || stopped_)
    {
        return;
    }

    lastStop_ = findStopWindow();

    if (!lastStop_.valid || !lastStop_.steady)
    {
        steadySince_ = GREAT;
        return;
    }

    // The criterion must hold at every row over the last third of the
    // window (a single agreement can be chance: a 3D run at 20 samples
    // agreed to 0.5 % at one row and to 1.1 % one step later)
    const scalar tNow = tHist_.last();
    steadySince_ = min(steadySince_, tNow);
    if (tNow - steadySince_ < (lastStop_.tEnd - lastStop_.tStart)/3)
    {
        return;
    }

    stopped_ = true;
    stopTime_ = time_.value();

    // The next time step is the last; it is written
    time_.stopAt(Time::stopAtControls::saWriteNow);

    Info<< type() << " " << name() << ": steady state at time "
        << time_.timeName() << ": Q = " << lastStop_.Q
        << " kg/s, thirds of the window " << lastStop_.tStart << " to "
        << lastStop_.tEnd << " s differ by " << lastStop_.spread
        << " <= tolerance " << stopTolerance_
        << "; the run ends after the next time step, which is written"
        << endl;

    if (Pstream::master() && writeToFile())
    {
        file()
            << "# Steady state at time = " << time_.timeName()
            << ": Q = " << lastStop_.Q << " kg/s, thirds differ by "
            << lastStop_.spread << " <= " << stopTolerance_
            << "; stopping" << endl;
    }
}


void Foam::functionObjects::orificeMassFlow::reportSteady()
{
    // With a steady-state stop that fired, its trailing window is the
    // steady window; otherwise the longest band of the whole history
    const stopWindow sw(findStopWindow());
    const bool useStop = stopEnabled_ && stopped_ && sw.valid;

    steadyWindow w(findSteadyWindow());
    if (useStop)
    {
        w.found = true;
        w.Q = sw.Q;
        w.QMean = sw.QMean;
        w.QStd = sw.QStd;
        w.halvesDiff = sw.halvesDiff;
        w.tStart = sw.tStart;
        w.tEnd = sw.tEnd;
        w.nSamples = sw.nSamples;
    }

    const bool haveModel = model_.valid();
    siloFlowModel::result r{};
    if (haveModel)
    {
        r = model_->solve(Qair_);
    }
    const scalar modelDiff =
        (haveModel && w.found && r.Q > 0) ? (w.Q - r.Q)/r.Q : 0;

    Info<< type() << " " << name() << " steady discharge:" << nl;

    if (stopEnabled_)
    {
        if (useStop)
        {
            Info<< "    steady stop     at " << stopTime_ << " s: Q known"
                << " to " << stopTolerance_ << " (thirds differ by "
                << sw.spread << ")" << nl;
        }
        else
        {
            Info<< "    steady stop     NOT reached by the end time "
                << time_.timeName() << " s: the thirds of the last window"
                << " (" << sw.tStart << " to " << sw.tEnd << " s) differ by "
                << (sw.valid ? sw.spread : GREAT) << " > tolerance "
                << stopTolerance_ << "; Q below is from the longest"
                << " steady band and is not known to that tolerance" << nl;
        }
    }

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
    if (stopEnabled_)
    {
        setResult("steadyStop", label(useStop));
        setResult("stopSpread", sw.valid ? sw.spread : GREAT);
    }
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
        << "samples         " << tHist_.size() << nl
        << "method          "
        << (useStop ? "steadyStop" : "longestBand")
        << "  // steadyStop: trailing window of the stop" << nl;

    if (stopEnabled_)
    {
        os  << "steadyStop      " << (useStop ? "yes" : "no")
            << "  // yes: stopped at the steady state; no: ran to the end"
            << " time without Q known to the tolerance" << nl
            << "stopTolerance   " << stopTolerance_ << nl
            << "stopMinWindow   " << stopMinWindow_ << "  // s" << nl
            << "stopSpread      " << (sw.valid ? sw.spread : GREAT)
            << "  // (max - min)/Q of the slopes of the thirds of the"
            << " trailing window" << nl;
        if (useStop)
        {
            os  << "stopTime        " << stopTime_ << "  // s" << nl;
        }
        os  << "endTime         " << time_.value() << "  // s" << nl;
    }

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
