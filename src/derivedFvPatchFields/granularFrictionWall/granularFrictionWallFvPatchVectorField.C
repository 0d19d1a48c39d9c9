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
#include "granularFrictionWallFvPatchVectorField.H"
#include "addToRunTimeSelectionTable.H"
#include "volFields.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::granularFrictionWallFvPatchVectorField::
granularFrictionWallFvPatchVectorField
(
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF
)
:
    partialSlipFvPatchVectorField(p, iF),
    muW_(0),
    pName_("p"),
    etaName_("eta"),
    alphaName_("alpha.grains")
{
    valueFraction() = 1;
}


Foam::granularFrictionWallFvPatchVectorField::
granularFrictionWallFvPatchVectorField
(
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF,
    const dictionary& dict
)
:
    partialSlipFvPatchVectorField(p, iF),
    muW_(0),
    pName_(dict.getOrDefault<word>("p", "p")),
    etaName_(dict.getOrDefault<word>("eta", "eta")),
    alphaName_(dict.getOrDefault<word>("alpha", "alpha.grains"))
{
    if (!dict.found("muW"))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'muW' (wall friction coefficient, valid range [0, 2])"
            << " not found for patch " << p.name() << " of field "
            << iF.name() << " in " << dict.name() << exit(FatalIOError);
    }
    muW_ = dict.get<scalar>("muW");
    if (!(muW_ >= 0 && muW_ <= 2))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'muW' = " << muW_ << " for patch " << p.name()
            << " of field " << iF.name() << " in " << dict.name()
            << " is out of range: valid range is [0, 2]"
            << exit(FatalIOError);
    }
    refValue() = Zero;
    valueFraction() = 1;            // no-slip until the fields exist
    evaluate();
}


Foam::granularFrictionWallFvPatchVectorField::
granularFrictionWallFvPatchVectorField
(
    const granularFrictionWallFvPatchVectorField& ptf,
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF,
    const fvPatchFieldMapper& mapper
)
:
    partialSlipFvPatchVectorField(ptf, p, iF, mapper),
    muW_(ptf.muW_),
    pName_(ptf.pName_),
    etaName_(ptf.etaName_),
    alphaName_(ptf.alphaName_)
{}


Foam::granularFrictionWallFvPatchVectorField::
granularFrictionWallFvPatchVectorField
(
    const granularFrictionWallFvPatchVectorField& ptf
)
:
    partialSlipFvPatchVectorField(ptf),
    muW_(ptf.muW_),
    pName_(ptf.pName_),
    etaName_(ptf.etaName_),
    alphaName_(ptf.alphaName_)
{}


Foam::granularFrictionWallFvPatchVectorField::
granularFrictionWallFvPatchVectorField
(
    const granularFrictionWallFvPatchVectorField& ptf,
    const DimensionedField<vector, volMesh>& iF
)
:
    partialSlipFvPatchVectorField(ptf, iF),
    muW_(ptf.muW_),
    pName_(ptf.pName_),
    etaName_(ptf.etaName_),
    alphaName_(ptf.alphaName_)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::scalarField>
Foam::granularFrictionWallFvPatchVectorField::slipFraction() const
{
    tmp<scalarField> ts(new scalarField(size(), Zero));
    const objectRegistry& db = this->db();
    if
    (
        !db.foundObject<volScalarField>(pName_)
     || !db.foundObject<volScalarField>(etaName_)
    )
    {
        return ts;                  // before the solver made them: stick
    }
    const label patchi = patch().index();
    const scalarField pc
    (
        max
        (
            db.lookupObject<volScalarField>(pName_).boundaryField()[patchi]
           .patchInternalField(),
            scalar(0)
        )
    );
    const scalarField etac
    (
        db.lookupObject<volScalarField>(etaName_).boundaryField()[patchi]
       .patchInternalField()
    );
    const vectorField nHat(patch().nf());
    const vectorField Uc(patchInternalField());
    const scalarField magUt(mag(Uc - nHat*(nHat & Uc)));
    const scalarField delta(1.0/patch().deltaCoeffs());

    scalarField& s = ts.ref();
    forAll(s, facei)
    {
        const scalar drive = etac[facei]*magUt[facei];
        s[facei] =
            drive > VSMALL
          ? max(scalar(0), 1 - muW_*pc[facei]*delta[facei]/drive)
          : 0;
    }
    return ts;
}


void Foam::granularFrictionWallFvPatchVectorField::updateCoeffs()
{
    if (updated())
    {
        return;
    }

    scalarField alphac(size(), 1.0);
    if (db().foundObject<volScalarField>(alphaName_))
    {
        alphac = min
        (
            max
            (
                db().lookupObject<volScalarField>(alphaName_)
               .boundaryField()[patch().index()].patchInternalField(),
                scalar(0)
            ),
            scalar(1)
        );
    }
    valueFraction() = 1 - alphac*slipFraction();

    partialSlipFvPatchVectorField::updateCoeffs();
}


void Foam::granularFrictionWallFvPatchVectorField::write(Ostream& os) const
{
    fvPatchVectorField::write(os);
    os.writeEntry("muW", muW_);
    os.writeEntryIfDifferent<word>("p", "p", pName_);
    os.writeEntryIfDifferent<word>("eta", "eta", etaName_);
    os.writeEntryIfDifferent<word>("alpha", "alpha.grains", alphaName_);
    writeEntry("value", os);
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
    makePatchTypeField
    (
        fvPatchVectorField,
        granularFrictionWallFvPatchVectorField
    );
}

// ************************************************************************* //
