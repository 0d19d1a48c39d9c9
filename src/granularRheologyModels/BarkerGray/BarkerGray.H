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
    Foam::granularViscosityModels::BarkerGray

Group
    grpGranularRheologyModels

Description
    The partially regularised mu(I) rheology of Barker and Gray (2017),
    J. Fluid Mech. 828, 5-32: plain mu(I) above I_N, and below it

    \f[
        \mu(I) = \sqrt{\frac{\alpha}{\ln(A/I)}}
    \f]

    with A and alpha set so that mu and its derivative are continuous at
    I_N.  With I_N at (or above) the lower end of the well-posed window of
    the plain law (Barker et al. 2015), the law is well posed for all
    I < I_max; the high-I end (I > ~1) is left as in mu(I) ("partial").
    Inside the well-posed window it equals mu(I).  The window (and with it
    the default I_N and the illPosed indicator, which reports where the
    plain law would be ill-posed) is computed from this model's muS,
    deltaMu and I0.

Usage
    \table
        Property     | Description                     | Required | Default
        muS, deltaMu, I0 | as for muI                  | yes      |
        IN           | matching inertial number        | no  | lower end of the well-posed window
    \endtable

    \verbatim
    granularViscosityModel BarkerGray;
    BarkerGrayCoeffs { muS 0.4; deltaMu 0.28; I0 0.4; }
    \endverbatim

SourceFiles
    BarkerGray.C

\*---------------------------------------------------------------------------*/

#ifndef granularViscosityModels_BarkerGray_H
#define granularViscosityModels_BarkerGray_H

#include "muI.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace granularViscosityModels
{

/*---------------------------------------------------------------------------*\
                          Class BarkerGray Declaration
\*---------------------------------------------------------------------------*/

class BarkerGray
:
    public muI
{
    // Private Data

        //- Matching inertial number
        scalar IN_;

        //- Coefficients of the low-I branch
        scalar A_;
        scalar alpha_;


public:

    //- Runtime type information
    TypeName("BarkerGray");


    // Constructors

        //- Construct from the granular properties dictionary
        explicit BarkerGray(const dictionary& dict);


    //- Destructor
    virtual ~BarkerGray() = default;


    // Member Functions

        //- Names of the coefficients in <law>Coeffs
        virtual wordList coeffNames() const
        {
            return wordList({"muS", "deltaMu", "I0", "IN"});
        }

        scalar IN() const { return IN_; }

        //- Friction coefficient
        virtual scalar mu(const scalar I) const;

        //- Print the coefficients
        virtual void writeData(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace granularViscosityModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
