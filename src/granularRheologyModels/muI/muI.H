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
    Foam::granularViscosityModels::muI

Group
    grpGranularRheologyModels

Description
    The mu(I) rheology of Jop, Forterre and Pouliquen (2006) as used by
    Zhou et al. (2019), Eq. (9):

    \f[
        \mu(I) = \mu_s + \frac{\Delta\mu}{I_0/I + 1}
    \f]

    with the viscosity capped at etaMax, floored at etaMin and the pressure
    clipped at zero (see granularViscosityModel).  I -> 0 gives mu_s (a yield
    stress), I -> infinity gives mu_s + deltaMu.  The ill-posedness
    indicator (illPosed, Barker et al. 2015) uses these muS, deltaMu and
    I0; the start-up log prints the well-posed window they give.

Usage
    \table
        Property     | Description                     | Required | Default
        muS          | static friction coefficient     | yes      |
        deltaMu      | mu_2 - mu_s                     | yes      |
        I0           | reference inertial number       | yes      |
    \endtable

    \verbatim
    granularViscosityModel muI;
    d       538e-6;
    rhoP    2500;
    etaMax  50;
    muICoeffs
    {
        muS      0.4;
        deltaMu  0.28;
        I0       0.4;
    }
    \endverbatim

SourceFiles
    muI.C

\*---------------------------------------------------------------------------*/

#ifndef granularViscosityModels_muI_H
#define granularViscosityModels_muI_H

#include "granularViscosityModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace granularViscosityModels
{

/*---------------------------------------------------------------------------*\
                             Class muI Declaration
\*---------------------------------------------------------------------------*/

class muI
:
    public granularViscosityModel
{
protected:

    // Protected Data

        dimensionedScalar muS_;
        dimensionedScalar deltaMu_;
        dimensionedScalar I0_;


public:

    //- Runtime type information
    TypeName("muI");


    // Constructors

        //- Construct from the granular properties dictionary
        explicit muI(const dictionary& dict);


    //- Destructor
    virtual ~muI() = default;


    // Member Functions

        //- Names of the coefficients in <law>Coeffs
        virtual wordList coeffNames() const
        {
            return wordList({"muS", "deltaMu", "I0"});
        }

        scalar muS() const { return muS_.value(); }
        scalar deltaMu() const { return deltaMu_.value(); }
        scalar I0() const { return I0_.value(); }

        //- The plain mu(I) law
        scalar muPlain(const scalar I) const
        {
            return muS_.value() + deltaMu_.value()*I/(I0_.value() + I);
        }

        //- Friction coefficient
        virtual scalar mu(const scalar I) const
        {
            return muPlain(I);
        }

        //- Print the coefficients
        virtual void writeData(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace granularViscosityModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
