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

#include "airInjectionPressureFvPatchScalarField.H"
#include "addToRunTimeSelectionTable.H"
#include "volFields.H"
#include "surfaceFields.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::airInjectionPressureFvPatchScalarField::
airInjectionPressureFvPatchScalarField
(
    const fvPatch& p,
    const DimensionedField<scalar, volMesh>& iF
)
:
    fixedGradientFvPatchScalarField(p, iF),
    Qair_(),
    phiName_("phi"),
    KName_("Kpf"),
    scale_(1)
{}


Foam::airInjectionPressureFvPatchScalarField::
airInjectionPressureFvPatchScalarField
(
    const fvPatch& p,
    const DimensionedField<scalar, volMesh>& iF,
    const dictionary& dict
)
:
    fixedGradientFvPatchScalarField(p, iF),
    Qair_(Function1<scalar>::New("Qair", dict)),
    phiName_(dict.getOrDefault<word>("phi", "phi")),
    KName_(dict.getOrDefault<word>("K", "Kpf")),
    scale_(dict.getOrDefault<scalar>("scale", 1))
{
    if (!(scale_ > 0))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'scale' = " << scale_ << " on patch " << p.name()
            << " must be > 0" << exit(FatalIOError);
    }
    if (dict.found("value"))
    {
        fvPatchScalarField::operator=(scalarField("value", dict, p.size()));
    }
    else
    {
        fvPatchScalarField::operator=(patchInternalField());
    }
    gradient() = 0;

    const scalar q0 = Qair_->value(db().time().timeOutputValue());
    if (q0 < 0)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'Qair' = " << q0 << " m3/s on patch " << p.name()
            << " of field " << internalField().name()
            << " is negative: the injected air flow rate must be >= 0"
            << " (0 = closed top)" << exit(FatalIOError);
    }
}


Foam::airInjectionPressureFvPatchScalarField::
airInjectionPressureFvPatchScalarField
(
    const airInjectionPressureFvPatchScalarField& ptf,
    const fvPatch& p,
    const DimensionedField<scalar, volMesh>& iF,
    const fvPatchFieldMapper& mapper
)
:
    fixedGradientFvPatchScalarField(ptf, p, iF, mapper),
    Qair_(ptf.Qair_.clone()),
    phiName_(ptf.phiName_),
    KName_(ptf.KName_),
    scale_(ptf.scale_)
{}


Foam::airInjectionPressureFvPatchScalarField::
airInjectionPressureFvPatchScalarField
(
    const airInjectionPressureFvPatchScalarField& ptf
)
:
    fixedGradientFvPatchScalarField(ptf),
    Qair_(ptf.Qair_.clone()),
    phiName_(ptf.phiName_),
    KName_(ptf.KName_),
    scale_(ptf.scale_)
{}


Foam::airInjectionPressureFvPatchScalarField::
airInjectionPressureFvPatchScalarField
(
    const airInjectionPressureFvPatchScalarField& ptf,
    const DimensionedField<scalar, volMesh>& iF
)
:
    fixedGradientFvPatchScalarField(ptf, iF),
    Qair_(ptf.Qair_.clone()),
    phiName_(ptf.phiName_),
    KName_(ptf.KName_),
    scale_(ptf.scale_)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::airInjectionPressureFvPatchScalarField::Qair() const
{
    const scalar q = Qair_->value(db().time().timeOutputValue());
    if (q < 0)
    {
        FatalErrorInFunction
            << "Qair = " << q << " m3/s at time "
            << db().time().timeName() << " on patch " << patch().name()
            << " of field " << internalField().name()
            << " is negative: the injected air flow rate must be >= 0"
            << exit(FatalError);
    }
    return q;
}


void Foam::airInjectionPressureFvPatchScalarField::updateCoeffs()
{
    if (updated())
    {
        return;
    }

    const surfaceScalarField& phi =
        db().lookupObject<surfaceScalarField>(phiName_);
    const scalarField& phip =
        patch().patchField<surfaceScalarField, scalar>(phi);
    const volScalarField& K = db().lookupObject<volScalarField>(KName_);
    const scalarField& Kp = K.boundaryField()[patch().index()];

    const scalar S = gSum(patch().magSf());
    const scalar wIn = (Qair()/scale_ + gSum(phip))/S;

    gradient() = wIn/max(Kp, scalar(VSMALL));

    fixedGradientFvPatchScalarField::updateCoeffs();
}


void Foam::airInjectionPressureFvPatchScalarField::write(Ostream& os) const
{
    fvPatchScalarField::write(os);
    Qair_->writeData(os);
    os.writeEntryIfDifferent<word>("phi", "phi", phiName_);
    os.writeEntryIfDifferent<word>("K", "Kpf", KName_);
    os.writeEntryIfDifferent<scalar>("scale", 1, scale_);
    writeEntry("value", os);
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
    makePatchTypeField
    (
        fvPatchScalarField,
        airInjectionPressureFvPatchScalarField
    );
}

// ************************************************************************* //
