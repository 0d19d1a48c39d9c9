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
    Foam::orificeFlux

Description
    The flux sum of orificeMassFlow: the orifice patches (names, regular
    expressions or groups; each must match a patch, none may be coupled),
    the mass flow rate out through every patch
    \f[
        Q_p = f \sum_{f \in p} \alpha\phi_f
    \f]
    (or \f$ f \sum \alpha_b \phi_f \f$ without a registered alphaPhi),
    summed over the processors, and the mass in the domain
    \f$ f \sum_c \alpha_c V_c \f$, with \f$ f \f$ = scale*rho.

SourceFiles
    orificeFlux.C

\*---------------------------------------------------------------------------*/

#ifndef orificeFlux_H
#define orificeFlux_H

#include "fvMesh.H"
#include "volFieldsFwd.H"
#include "surfaceFieldsFwd.H"
#include "wordRes.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class orificeFlux Declaration
\*---------------------------------------------------------------------------*/

class orificeFlux
{
    // Private Data

        const fvMesh& mesh_;

        //- Patch names or regular expressions (or groups)
        wordRes patchNames_;

        //- Indices of the orifice patches
        labelList patchIDs_;


public:

    // Constructors

        //- Construct for a mesh (no patches until read)
        explicit orificeFlux(const fvMesh& mesh);


    // Member Functions

        //- Resolve the entry 'patches'; FatalIOError for an empty list,
        //  an unknown or a coupled patch
        void read(const dictionary& dict);

        //- Indices of the orifice patches
        const labelList& patchIDs() const
        {
            return patchIDs_;
        }

        //- Names of the orifice patches
        wordList patchNames() const;

        //- Mass flow rate out through each patch of the mesh [kg/s]
        //  (factor times the flux sum; 0 on coupled patches), summed over
        //  the processors; alpha*phi where alphaPhiPtr is null
        scalarField patchOutflow
        (
            const scalar factor,
            const volScalarField& alpha,
            const surfaceScalarField* alphaPhiPtr,
            const surfaceScalarField* phiPtr
        ) const;

        //- Mass in the domain [kg]: factor times sum alpha V
        scalar mass(const scalar factor, const volScalarField& alpha) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
