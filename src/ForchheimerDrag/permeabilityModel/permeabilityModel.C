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

#include "permeabilityModel.H"
#include "checkedEntries.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(permeabilityModel, 0);
    defineRunTimeSelectionTable(permeabilityModel, dictionary);
}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

void Foam::permeabilityModel::checkPhi(const scalar phi, const char* law)
{
    if (!(phi > 0 && phi < 1))
    {
        FatalErrorInFunction
            << "Volume fraction phi = " << phi << " is outside (0, 1) in the "
            << law << " permeability law" << exit(FatalError);
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::permeabilityModel::permeabilityModel(const dictionary& dict)
:
    coeffs_
    (
        checkedEntries::coeffsDict
        (
            dict, dict.get<word>("permeabilityModel") + "Coeffs"
        )
    )
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::wordList Foam::permeabilityModel::keywords(const dictionary& dict)
{
    wordList k({"permeabilityModel"});
    if (dict.found("permeabilityModel"))
    {
        const word coeffsName(dict.get<word>("permeabilityModel") + "Coeffs");
        if (dict.isDict(coeffsName))
        {
            k.append(coeffsName);
        }
        else
        {
            k.append(New(dict)->coeffNames());
        }
    }
    return k;
}


// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::permeabilityModel>
Foam::permeabilityModel::New(const dictionary& dict)
{
    const word modelType(dict.get<word>("permeabilityModel"));

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict,
            "permeabilityModel",
            modelType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    autoPtr<permeabilityModel> model(cstrIter()(dict));

    // Unknown keywords in <model>Coeffs stop with the nearest valid name
    const word coeffsName(modelType + "Coeffs");
    if (dict.isDict(coeffsName))
    {
        checkedEntries::checkKeywords
        (
            dict.subDict(coeffsName), model->coeffNames()
        );
    }
    return model;
}


// ************************************************************************* //
