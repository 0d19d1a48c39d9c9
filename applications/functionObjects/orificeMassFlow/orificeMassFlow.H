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

Class
    Foam::functionObjects::orificeMassFlow

Group
    grpFieldFunctionObjects

Description
    Granular mass flow rate out of a silo through one or more patches
    (the orifice), the discharged and remaining granular mass, the mass
    balance, and the steady discharge rate at the end of the run, compared
    with the analytical model of Zhou et al. (2019) if asked.

    Every time step (execute):
    \f[
        Q_i = \rho \sum_{f \in orifice} \alpha\phi_f, \quad
        M_d = \sum_n Q_i^n \Delta t^n, \quad
        M = \rho \sum_c \alpha_c V_c
    \f]
    \f[
        \epsilon = \frac{M + \sum_n \rho \sum_{f \in all} \alpha\phi_f
        \Delta t^n - M_0}{M_0}
    \f]
    with \f$ \alpha\phi \f$ the MULES-limited granular flux that updated
    alpha (\c alphaPhi0.grains), so that the balance is exact up to the
    solver's round-off; \f$ \rho = \phi_b \rho_p \f$ the bulk density.
    Positive values leave the domain.  Outflow through the other patches
    is written as \c otherOutflow so that a run losing grains through the
    top shows it.

    At end() the steady window is found: over the flow period (Q_i above
    a quarter of its maximum),
    the samples whose running mean of Q_i (over \c steadyAveraging of the
    period) is within \c steadyTolerance of the median Q_i; the longest
    contiguous run of them is the window.  Q is the least-squares slope of
    the discharged mass against time over the window; its spread is the
    standard deviation of Q_i in the window and the relative difference of
    the slopes of its first and second halves.

    Steady-state stop (optional sub-dictionary steadyStop): after each row
    the trailing window (the second half of the flow so far, at least
    minWindow) is split in thirds; when the least-squares slopes of the
    discharged mass over the thirds (10 samples each at least) agree to
    the tolerance (relative to the slope over the window) at every row
    for a third of the window, the run is ended (stopAt writeNow: the
    next step is the last and is written) and the window's slope is the
    steady Q.  A run reaching endTime without that says so.

    Restart: the initial mass, the discharged mass and the cumulative
    outflows are kept in the function-object state (\<time\>/uniform/
    functionObjects/functionObjectProperties), together with the start
    time of the first run.  A restarted run goes on writing into the file
    of the first run: rows later than the restart time are dropped, a
    comment line marks the restart, and new rows are appended, so that
    one continuous record results.  The Q_i history for the steady window
    is reloaded from that file.

Usage
    \verbatim
    orificeMassFlow1
    {
        type            orificeMassFlow;
        libs            ("libgranularFunctionObjects.so");
        patches         (orifice);
        alpha           alpha.grains;
        alphaPhi        alphaPhi0.grains;
        phi             phi;
        rho             1500;
        steadyTolerance 0.1;
        steadyStop
        {
            tolerance       0.005;
            minWindow       0.02;
            restartWindow   no;
        }
        analytical
        {
            silo    cylinderBottomDisk;
            D       0.01;
            d       538e-6;
            Qair    2e-4;
        }
        writeControl    timeStep;
        writeInterval   1;
    }
    \endverbatim

    Where the entries comprise:
    \table
        Property     | Description                         | Required | Default
        type         | type name: orificeMassFlow          | yes |
        patches      | orifice patch names (wordRes, groups) | yes |
        alpha        | granular volume fraction field (2)  | no  | alpha.grains
        alphaPhi     | granular flux [m3/s] (1,2) | no  | alphaPhi0.grains
        phi          | mixture volumetric flux [m3/s]      | no  | phi
        rho          | density of alpha [kg/m3] (2)        | no  | phib*rhoP
        scale        | mesh-to-silo factor: 360/angle (wedge), silo/mesh thickness (2D slice) | no | 1
        steadyTolerance | relative band of the steady window | no | 0.1
        steadyAveraging | running-mean width / flow period | no  | 0.05
        steadyStop   | tolerance, minWindow [s], restartWindow | no |
        analytical   | siloFlowModel dict, plus Qair [m3/s] | no |
        writePrecision | digits in the .dat file           | no  | controlDict
        log          | write to standard output            | no  | yes
    \endtable

    (1) If not registered, alpha_b*phi on the patches is used instead (said
    once in the log; the balance is then approximate).
    (2) With a variable packing registered by the solver (grainFraction,
    grainPhi0), the defaults are grainFraction, grainPhi0 and rho = rhoP.

    Without \c rho, phib (dimless) and rhoP [kg/m3] are read from the top
    level of constant/granularProperties.  Without phib and rhoP of its
    own, the analytical sub-dictionary takes those of granularProperties
    when that file exists.

    Output, in postProcessing/\<name\>/\<first start time\>/:
    - orificeMassFlow.dat (all columns, time too, at writePrecision):
      Time, Qi [kg/s], discharged [kg], remaining [kg],
      balanceError [-], otherOutflow [kg/s], and with several patches one
      Q_\<patch\> [kg/s] column each;
    - steadyFlow.dat: key-value lines of the steady window (and of the
      analytical model), rewritten at end().

    Results (setResult): Qi, discharged, remaining, balanceError,
    otherOutflow; at end() Q, QStd, QHalvesDiff, tStart, tEnd and
    QModel, QModelDiff.

    Note: accumulation assumes execution every time step (the default
    executeControl); a skipped step is warned about.

See also
    Foam::functionObjects::continuityError
    Foam::functionObjects::fvMeshFunctionObject
    Foam::functionObjects::writeFile
    Foam::siloFlowModel

SourceFiles
    orificeMassFlow.C
    orificeMassFlowSteady.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_orificeMassFlow_H
#define functionObjects_orificeMassFlow_H

#include "fvMeshFunctionObject.H"
#include "writeFile.H"
#include "wordRes.H"
#include "DynamicList.H"
#include "volFieldsFwd.H"
#include "siloFlowModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                       Class orificeMassFlow Declaration
\*---------------------------------------------------------------------------*/

class orificeMassFlow
:
    public fvMeshFunctionObject,
    public writeFile
{
public:

    //- Steady window of the discharge
    struct steadyWindow
    {
        bool found;
        scalar Q;           //!< slope of discharged mass vs time [kg/s]
        scalar QMean;       //!< mean of Q_i in the window [kg/s]
        scalar QStd;        //!< standard deviation of Q_i [kg/s]
        scalar QMedian;     //!< median Q_i over the positive flow [kg/s]
        scalar halvesDiff;  //!< (Q_2nd half - Q_1st half)/Q
        scalar tStart;
        scalar tEnd;
        label nSamples;
    };

    //- Trailing window of the steady-state stop
    struct stopWindow
    {
        bool valid;         //!< enough flow and samples to judge
        bool steady;        //!< thirds agree within the tolerance
        scalar Q;           //!< slope of discharged mass vs time [kg/s]
        scalar Q1;          //!< slope over the first third [kg/s]
        scalar Q2;          //!< slope over the second third [kg/s]
        scalar Q3;          //!< slope over the last third [kg/s]
        scalar spread;      //!< (max - min of Q1, Q2, Q3)/Q
        scalar halvesDiff;  //!< (Q 2nd half - Q 1st half)/Q
        scalar QMean;       //!< mean of Q_i in the window [kg/s]
        scalar QStd;        //!< standard deviation of Q_i [kg/s]
        scalar tStart;
        scalar tEnd;
        label nSamples;
    };


private:

    // Private Data

        //- Patch names or regular expressions (or groups)
        wordRes patchNames_;

        //- Indices of the orifice patches
        labelList patchIDs_;

        //- Name of the granular volume fraction field
        word alphaName_;

        //- Name of the granular volumetric flux
        word alphaPhiName_;

        //- Name of the mixture volumetric flux
        word phiName_;

        //- Bulk density [kg/m3]
        scalar rho_;

        //- Mesh-to-silo factor (360/angle for a wedge, ...)
        scalar scale_;

        //- Relative band of the steady window
        scalar steadyTolerance_;

        //- Width of the running mean, fraction of the flow period
        scalar steadyAveraging_;

        //- Steady-state stop requested (sub-dictionary steadyStop)
        bool stopEnabled_;

        //- Relative tolerance on the steady Q
        scalar stopTolerance_;

        //- Minimum length of the trailing window [s]
        scalar stopMinWindow_;

        //- Window starts no earlier than this run's start time
        bool stopRestartWindow_;

        //- Start time of this run (not of the first run)
        scalar runStartTime_;

        //- The stop was triggered (the run ends after the next step)
        bool stopped_;

        //- Time at which the stop was decided [s]
        scalar stopTime_;

        //- Start of the current run of steady evaluations [s] (GREAT:
        //  none); the stop needs a third of the window of them
        scalar steadySince_;

        //- Last evaluation of the trailing window
        stopWindow lastStop_;

        //- Names were given in the dictionary (otherwise the defaults
        //  follow the registered fields: grainFraction, grainPhi0)
        bool alphaGiven_;
        bool alphaPhiGiven_;

        //- Density is rhoP (solid fraction field) rather than phib*rhoP
        bool solidFraction_;

        //- Time index of the last row written
        label lastWriteIndex_;

        //- Analytical model (optional)
        autoPtr<siloFlowModel> model_;

        //- Air flow rate for the analytical model [m3/s]
        scalar Qair_;

        //- Fallback to alpha_b*phi reported
        bool fallbackReported_;

        //- Initial granular mass [kg] (negative: not yet known)
        scalar M0_;

        //- Cumulative mass out through the orifice patches [kg]
        scalar discharged_;

        //- Cumulative mass out through all patches [kg]
        scalar totalOut_;

        //- Time index of the last execute
        label lastTimeIndex_;

        //- Start time of the file being written (first run's start time)
        scalar fileStartTime_;

        // Current values

            scalar Qi_;
            scalarList QiPatch_;
            scalar otherQ_;
            scalar remaining_;
            scalar balanceError_;

        //- History of the written rows: time, Q_i, discharged
        DynamicList<scalar> tHist_;
        DynamicList<scalar> QHist_;
        DynamicList<scalar> mHist_;


    // Private Member Functions

        //- Resolve the patch names; FatalIOError for an unknown one
        void setPatches(const dictionary& dict);

        //- Read the bulk density (rho, or phib*rhoP of granularProperties)
        void readDensity(const dictionary& dict);

        //- Construct the analytical model from the 'analytical' entry
        void readAnalytical(const dictionary& dict);

        //- Open the output file; on restart, continue the first run's file
        void openFile();

        //- Granular mass in the domain [kg]
        scalar mass(const volScalarField& alpha) const;

        //- Steady window of the history
        steadyWindow findSteadyWindow() const;

        //- Read the steadyStop sub-dictionary
        void readStop(const dictionary& dict);

        //- Trailing window of the history for the steady-state stop
        stopWindow findStopWindow() const;

        //- Evaluate the stop criterion after a write; stop if met
        void checkStop();

        //- Value as it reads back from the file (writePrecision digits)
        scalar asWritten(const scalar v) const;

        //- Report the steady window (log, steadyFlow.dat, results)
        void reportSteady();

        //- No copy construct
        orificeMassFlow(const orificeMassFlow&) = delete;

        //- No copy assignment
        void operator=(const orificeMassFlow&) = delete;


protected:

    // Protected Member Functions

        //- Output file header information
        virtual void writeFileHeader(Ostream& os);


public:

    //- Runtime type information
    TypeName("orificeMassFlow");


    // Constructors

        //- Construct from Time and dictionary
        orificeMassFlow
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~orificeMassFlow() = default;


    // Member Functions

        //- Read the settings
        virtual bool read(const dictionary& dict);

        //- Accumulate the flow rate of this time step
        virtual bool execute();

        //- Write a row of the time series
        virtual bool write();

        //- Report the steady window
        virtual bool end();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
