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
    Foam::massBalance

Description
    The mass balance of orificeMassFlow: the initial granular mass M_0, the
    mass discharged through the orifice and the mass out through all
    patches, accumulated over the time steps,
    \f[
        M_d = \sum_n Q_i^n \Delta t^n, \quad
        \epsilon = \frac{M + \sum_n Q_{all}^n \Delta t^n - M_0}{M_0}
    \f]
    and its restart state (in the function-object properties: the
    scalars at the case's writePrecision, and \c exactState with the
    three sums at 17 significant digits, which is preferred on reading).

SourceFiles
    massBalance.C

\*---------------------------------------------------------------------------*/

#ifndef massBalance_H
#define massBalance_H

#include "stateFunctionObject.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class massBalance Declaration
\*---------------------------------------------------------------------------*/

class massBalance
{
    // Private Data

        //- Initial granular mass [kg] (negative: not yet known)
        scalar M0_;

        //- Cumulative mass out through the orifice patches [kg]
        scalar discharged_;

        //- Cumulative mass out through all patches [kg]
        scalar totalOut_;

        //- Mass in the domain [kg]
        scalar remaining_;

        //- (remaining + totalOut - M0)/M0
        scalar balanceError_;


public:

    // Constructors

        //- Construct not started
        massBalance();


    // Member Functions

        //- Restore the state of a previous run (if any)
        void readState(const functionObjects::stateFunctionObject& fo);

        //- Store the state for a restart
        void writeState(functionObjects::stateFunctionObject& fo) const;

        //- The initial mass is known
        bool started() const
        {
            return M0_ >= 0;
        }

        //- Set the initial mass [kg]
        void start(const scalar M0)
        {
            M0_ = M0;
        }

        //- Set the mass in the domain [kg] (before the first step)
        void setRemaining(const scalar remaining)
        {
            remaining_ = remaining;
        }

        //- Add a time step: out through the orifice Qi and through all
        //  patches QAll [kg/s], then remaining [kg] in the domain
        void add
        (
            const scalar Qi,
            const scalar QAll,
            const scalar deltaT,
            const scalar remaining
        );

        scalar M0() const
        {
            return M0_;
        }

        scalar discharged() const
        {
            return discharged_;
        }

        scalar remaining() const
        {
            return remaining_;
        }

        scalar balanceError() const
        {
            return balanceError_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
