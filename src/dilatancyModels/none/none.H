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
    Foam::dilatancyModels::none

Group
    grpGranularDilatancyModels

Description
    No dilatancy: the incompressible granular continuum of Zhou et al.
    (2019), Sec. III A, with the packing phib everywhere.  The solver then
    keeps no packing field and runs exactly as without a dilatancy model.

Usage
    \verbatim
    dilatancyModel  none;
    \endverbatim

SourceFiles
    none.C

\*---------------------------------------------------------------------------*/

#ifndef dilatancyModels_none_H
#define dilatancyModels_none_H

#include "dilatancyModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace dilatancyModels
{

/*---------------------------------------------------------------------------*\
                            Class none Declaration
\*---------------------------------------------------------------------------*/

class none
:
    public dilatancyModel
{
public:

    //- Runtime type information
    TypeName("none");


    // Constructors

        //- Construct from the granular properties and the bulk packing
        none(const dictionary& dict, const scalar phib);


    //- Destructor
    virtual ~none() = default;


    // Member Functions

        virtual bool active() const { return false; }
        virtual scalar phiMin() const { return phib_; }
        virtual scalar phiMax() const { return phib_; }
        virtual scalar phiEq(const scalar) const { return phib_; }
        virtual scalar tanPsi(const scalar, const scalar) const { return 0; }
        virtual scalar dTanPsiDphi(const scalar, const scalar) const
        {
            return 0;
        }
        virtual void writeData(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace dilatancyModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
