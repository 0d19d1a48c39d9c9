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
    balance, and the steady discharge rate, compared with the analytical
    model of Zhou et al. (2019) if asked.

    The function object composes one class a job (each in its folder
    here, each documented in its header):
    - orificeFlux: the orifice patches and the flux sum
      \f$ Q_i = \rho \sum_{f \in orifice} \alpha\phi_f \f$ (every step,
      execute), and the mass \f$ M = \rho \sum_c \alpha_c V_c \f$;
    - massBalance: \f$ M_d = \sum_n Q_i^n \Delta t^n \f$, the balance
      error \f$ \epsilon = (M + \sum_n \rho \sum_{f \in all} \alpha\phi_f
      \Delta t^n - M_0)/M_0 \f$ and its restart state (\<time\>/uniform/
      functionObjects/functionObjectProperties);
    - dischargeRecord: the .dat file and its restart continuation (a
      restarted run continues the first run's file: later rows dropped,
      a comment line, new rows appended; the history reloaded from it);
    - steadyBand: at end(), the longest band of rows whose running mean
      of Q_i is within steadyTolerance of the median Q_i;
    - steadyStopDetector: the optional steady-state stop (steadyStop):
      the slopes of the thirds of the trailing window agree to the
      tolerance for a third of the window; the run is then ended
      (stopAt writeNow: the next step is the last and is written);
    - siloModelComparison: the analytical model (Foam::siloFlowModel).

    \f$ \alpha\phi \f$ is the MULES-limited granular flux that updated
    alpha (\c alphaPhi0.grains), so that the balance is exact up to the
    solver's round-off; \f$ \rho = \phi_b \rho_p \f$ the bulk density.
    Positive values leave the domain.  Outflow through the other patches
    is written as \c otherOutflow so that a run losing grains through the
    top shows it.

    granularProperties (for rho and the model's phib, rhoP) is the one the
    solver registered; it is read from constant/ only when running outside
    the solver (lookupGranularProperties).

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
            windowFraction  0.5;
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

    Where the entries comprise (the class that reads each in brackets):
    \table
        Property     | Description                         | Required | Default
        type         | type name: orificeMassFlow          | yes |
        patches      | orifice patch names (wordRes, groups) [orificeFlux] | yes |
        alpha        | granular volume fraction field (2)  | no  | alpha.grains
        alphaPhi     | granular flux [m3/s] (1,2) | no  | alphaPhi0.grains
        phi          | mixture volumetric flux [m3/s]      | no  | phi
        rho          | density of alpha [kg/m3] (2)        | no  | phib*rhoP
        scale        | mesh-to-silo factor: 360/angle (wedge), silo/mesh thickness (2D slice) | no | 1
        steadyTolerance | relative band of the steady window [steadyBand] | no | 0.1
        steadyAveraging | running-mean width / flow period [steadyBand] | no  | 0.05
        steadyStop   | enabled, tolerance, minWindow [s], restartWindow, windowFraction [steadyStopDetector] | no |
        analytical   | siloFlowModel dict, plus Qair [m3/s] [siloModelComparison] | no |
        writePrecision | digits in the .dat file [dischargeRecord] | no  | controlDict
        log          | write to standard output            | no  | yes
    \endtable

    (1) If not registered, alpha_b*phi on the patches is used instead (said
    once in the log; the balance is then approximate).
    (2) With a variable packing registered by the solver (grainFraction,
    grainPhi0), the defaults are grainFraction, grainPhi0 and rho = rhoP.

    Without \c rho, phib (dimless) and rhoP [kg/m3] are taken from the top
    level of granularProperties.  Without phib and rhoP of its own, the
    analytical sub-dictionary takes those of granularProperties when there
    is one.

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
    orificeFlux/orificeFlux.C
    massBalance/massBalance.C
    dischargeRecord/dischargeRecord.C
    steadyWindow/dischargeStats.C
    steadyWindow/steadyBand.C
    steadyWindow/steadyStopDetector.C
    modelComparison/siloModelComparison.C
    lookupGranularProperties.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_orificeMassFlow_H
#define functionObjects_orificeMassFlow_H

#include "fvMeshFunctionObject.H"
#include "orificeFlux.H"
#include "massBalance.H"
#include "dischargeRecord.H"
#include "steadyBand.H"
#include "steadyStopDetector.H"
#include "siloModelComparison.H"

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
    public fvMeshFunctionObject
{
    // Private Data

        //- Name of the granular volume fraction field
        word alphaName_;

        //- Name of the granular volumetric flux
        word alphaPhiName_;

        //- Name of the mixture volumetric flux
        word phiName_;

        //- Names were given in the dictionary (otherwise the defaults
        //  follow the registered fields: grainFraction, grainPhi0)
        bool alphaGiven_;
        bool alphaPhiGiven_;

        //- Density is rhoP (solid fraction field) rather than phib*rhoP
        bool solidFraction_;

        //- Bulk density [kg/m3]
        scalar rho_;

        //- Mesh-to-silo factor (360/angle for a wedge, ...)
        scalar scale_;

        //- Orifice patches and flux sum
        orificeFlux flux_;

        //- Initial, discharged and remaining mass
        massBalance balance_;

        //- The time series file and its history
        dischargeRecord record_;

        //- Steady window of the whole history (end)
        steadyBand band_;

        //- Steady-state stop
        steadyStopDetector stop_;

        //- Analytical model
        siloModelComparison model_;

        //- Fallback to alpha_b*phi reported
        bool fallbackReported_;

        //- Time index of the last execute
        label lastTimeIndex_;

        //- Time index of the last row written
        label lastWriteIndex_;

        // Current values

            scalar Qi_;
            scalarList QiPatch_;
            scalar otherQ_;


    // Private Member Functions

        //- Read the bulk density (rho, or phib*rhoP of granularProperties)
        void readDensity
        (
            const dictionary& dict,
            const dictionary* granularProperties
        );

        //- Evaluate the stop criterion after a write; stop if met
        void checkStop();

        //- Report the steady window (log, steadyFlow.dat, results)
        void reportSteady();

        //- No copy construct
        orificeMassFlow(const orificeMassFlow&) = delete;

        //- No copy assignment
        void operator=(const orificeMassFlow&) = delete;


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
