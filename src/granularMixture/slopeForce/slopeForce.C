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

#include "slopeForce.H"
#include "fvMatrices.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * * //

namespace Foam
{
namespace fv
{
    defineTypeNameAndDebug(slopeForce, 0);
    addToRunTimeSelectionTable(option, slopeForce, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fv::slopeForce::slopeForce
(
    const word& name,
    const word& modelType,
    const dictionary& dict,
    const fvMesh& mesh
)
:
    option(name, modelType, dict, mesh),
    a_("acceleration", dimAcceleration, Zero)
{
    coeffs_.readEntry("fields", fieldNames_);
    if (fieldNames_.size() != 1)
    {
        FatalIOErrorInFunction(coeffs_)
            << "slopeForce " << name << ": 'fields' names one velocity"
            << " field, got " << fieldNames_ << exit(FatalIOError);
    }
    applied_.setSize(fieldNames_.size(), false);
    read(dict);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::fv::slopeForce::addSup
(
    fvMatrix<vector>& eqn,
    const label fieldi
)
{
    FatalErrorInFunction
        << "slopeForce " << name_ << " adds rho a: the solver must add the"
        << " sources of " << eqn.psi().name() << " with the density"
        << " (fvOptions(rho, U))" << exit(FatalError);
}


void Foam::fv::slopeForce::addSup
(
    const volScalarField& rho,
    fvMatrix<vector>& eqn,
    const label fieldi
)
{
    eqn += rho*a_;
}


bool Foam::fv::slopeForce::read(const dictionary& dict)
{
    if (!option::read(dict))
    {
        return false;
    }
    // OpenFOAM's own reading of the entry, its errors (a missing entry, a
    // wrong dimension set, a word for a number) turned into one clean stop
    // naming the file and the keyword, without a stack trace
    const bool throwingIO = FatalIOError.throwExceptions();
    const bool throwing = FatalError.throwExceptions();
    string why;
    try
    {
        a_ = dimensionedVector("acceleration", dimAcceleration, coeffs_);
    }
    catch (const Foam::error& err)
    {
        why = err.message();
    }
    FatalIOError.throwExceptions(throwingIO);
    FatalError.throwExceptions(throwing);
    if (why.size() || !std::isfinite(mag(a_.value())))
    {
        FatalIOErrorInFunction(coeffs_)
            << "slopeForce " << name_ << ": entry 'acceleration' in "
            << coeffs_.name() << ": "
            << (why.size() ? why : string("not a finite vector"))
            << nl << "    expected 'acceleration (ax ay az);' or"
            << " 'acceleration " << dimAcceleration << " (ax ay az);' [m/s2],"
            << " e.g. (g sin(theta) 0 0)" << exit(FatalIOError);
    }
    return true;
}


// ************************************************************************* //
