/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | granularDarcyFoam
   \\    /   O peration     |
    \\  /    A nd           |
     \\/     M anipulation  |
-------------------------------------------------------------------------------
Namespace
    Foam::mixtureDensity

Description
    The density of the grains-air mixture and its mass flux, in the two
    forms granularDarcyFoam uses (Zhou et al. 2019, Eqs. 10-14: one fluid
    whose density follows the granular region):

    - the paper's continuum, packing phib everywhere in the region:
          rho = alpha rho_g + (1 - alpha) rho_f,   rho_g = phib rho_p
      (twoRegion; alpha2 = 1 - alpha is passed as the solver holds it);
    - with a dilatancy model, the solid fraction c = alpha phi carries the
      grains and the pore gas fills the rest of the cell:
          rho = c (rho_p - rho_f) + rho_f
      (fromSolidFraction);
    - the mass flux of either: solidFlux (rho_s - rho_f) + phi rho_f, with
      solidFlux the region's (alphaPhi, rho_s = rho_g) or the solid
      fraction's flux (rho_s = rho_p) (massFlux).

    Each form is one function, so that the initial field (createFields.H,
    createDilatancyFields.H) and its update after the alpha step
    (alphaEqnSubCycle.H) cannot drift apart; tested in
    tests/unit/Test-granularMixture.

Usage
    \verbatim
    rho == mixtureDensity::twoRegion(alpha1, alpha2, rhoG, rhoAir);
    rhoPhi = mixtureDensity::massFlux(alphaPhi0, phi, rhoG, rhoAir);
    \endverbatim

SourceFiles
    mixtureDensity.H (inline)

\*---------------------------------------------------------------------------*/

#ifndef mixtureDensity_H
#define mixtureDensity_H

#include "volFields.H"
#include "surfaceFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace mixtureDensity
{

//- alpha rho_g + alpha2 rho_f (alpha2 = 1 - alpha): the paper's continuum
inline tmp<volScalarField> twoRegion
(
    const volScalarField& alpha1,
    const volScalarField& alpha2,
    const dimensionedScalar& rhoG,
    const dimensionedScalar& rhoF
)
{
    return alpha1*rhoG + alpha2*rhoF;
}

//- c (rho_p - rho_f) + rho_f: solid fraction c, the pore gas in the rest
inline tmp<volScalarField> fromSolidFraction
(
    const volScalarField& c,
    const dimensionedScalar& rhoP,
    const dimensionedScalar& rhoF
)
{
    return c*(rhoP - rhoF) + rhoF;
}

//- solidFlux (rho_s - rho_f) + phi rho_f: the mixture's mass flux
inline tmp<surfaceScalarField> massFlux
(
    const surfaceScalarField& solidFlux,
    const surfaceScalarField& phi,
    const dimensionedScalar& rhoS,
    const dimensionedScalar& rhoF
)
{
    return solidFlux*(rhoS - rhoF) + phi*rhoF;
}

} // End namespace mixtureDensity
} // End namespace Foam

#endif

// ************************************************************************* //
