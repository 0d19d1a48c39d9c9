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
    Foam::dilatancyModels::PailhaPouliquen

Group
    grpGranularDilatancyModels

Description
    Rate law of dilatancy of Roux and Radjai (1998) in the form of Pailha
    and Pouliquen (2009, J. Fluid Mech. 633, 115-135): the dilatancy angle
    is proportional to the distance of the packing from its equilibrium
    value at the local inertial number,

    \f[
        \div u_p = |\dot\gamma| \tan\psi, \qquad
        \tan\psi = \max(-\tan\psi_{max}, \min(K (\phi - \phi_{eq}(I)),
                   \tan\psi_{max})),
    \f]
    \f[
        \phi_{eq}(I) = \max\left(\frac{\phi_b}{1 + (b I)^n}, \phi_{min}\right),
    \f]

    with n = 1 the saturating equilibrium law of SedFoam (Chauchat et al.
    2017, Montella et al. 2021, J. Fluid Mech. 925, A13), whose static limit
    is the bulk packing phib of the silo.  n > 1 (not a literature law)
    confines the dilation to high I, near the exit: validation/dilatancy
    uses it as a probe of where the dilation sits.  The clip of tan(psi)
    is SedFoam's.
    The algebraic law phi = phi_eq(I) with mu(I) is ill-posed (Schaeffer
    et al. 2019); the rate form is not (Heyman et al. 2017; Barker et al.
    2017).  At the orifice and at the free surface p -> 0 and I ->
    infinity, so phi_eq is floored at phiMin.

Usage
    In constant/granularProperties:
    \verbatim
    dilatancyModel  PailhaPouliquen;
    PailhaPouliquenCoeffs
    {
        K           4;      // dilatancy constant
        b           0.9;    // phi_eq = phib/(1 + b I), calibrated
        phiMin      0.3;    // floor of phi and phi_eq
        phiMax      0.64;   // ceiling of phi (random close packing)
        tanPsiMax   0.4;    // clip of tan(psi)
        dilatationRelaxationTime 3e-3;  // lag of the imposed dilation [s]
        nonlocalLength 0;   // grain-scale filter of I in the rate law [m]
    }
    \endverbatim

    \table
        Property  | Description                               | Required | Default
        K         | dilatancy constant, tan(psi) = K (phi - phi_eq) | no | 4
        b         | slope of phi_eq = phib/(1 + b I)          | no       | 0.9
        n         | exponent: phi_eq = phib/(1 + (b I)^n), in [0.5, 4] (1: the law of SedFoam; other values only to study where the dilation sits) | no | 1
        phiMin    | floor of phi and phi_eq, in (0, phib]     | no       | 0.3
        phiMax    | ceiling of phi, in [phib, 1)              | no       | max(0.64, phib)
        tanPsiMax | clip of the dilatancy angle, (0, 1]       | no       | 0.4
        dilatationRelaxationTime | lag of the imposed dilation [s] (numerical: 1 ms leaves Q_i oscillating step to step in most silos, 3 ms does not; validation/dilatancy) | no | 3e-3
        nonlocalLength | length l [m] of the Helmholtz filter I_l - l^2 lap(I_l) = min(I, I_sat) whose I_l the rate law uses (0: the local I); needs the solver Inonlocal in system/fvSolution | no | 0
        poreGasSource | the dilation is the source of the pore-pressure equation (no: only to study its effect) | no | yes
        implicitRate | the dilation rate is linearly implicit in the packing it changes, k = abs(gammaDot) phi dtan(psi)/dphi (no: explicit, only to study the time step's part in Q; validation/formulations/probes.sh) | no | yes
        implicitRateForm | lag: the lagged update D += w (S - D) takes the weight w/(1 + w deltaT k), and a steady state is D = S whatever deltaT; target: the target S is divided by 1 + deltaT k (the scheme before, bit for bit; its steady Q falls with the time step) | no | lag
        localPermeability | the Ergun permeability is that of the local packing (no: of phib; only to study its effect) | no | yes
        permeabilityDilation | share w of the dilation the gas sees: permeability of phib - w (phib - phi), in [0, 1] (a diagnosis, not a literature value) | no | 1
        tensionViscosity | zeta [Pa s]: where the granular pressure is negative the grains separate at the rate alpha (-p)/zeta, imposed implicitly with the pressure (0: off, the continuum carries tension; a probe, validation/dilatancy) | no | 0
    \endtable

    With nonlocalLength > 0 the dilation near the orifice rim, where the
    local shear rate and I grow without bound as the mesh is refined, is
    spread over l, as the cooperative length of the nonlocal rheologies
    (a few grain diameters: Kamrin and Koval 2012, Bouzid et al. 2013).
    I_sat = (phib/phiMin - 1)^(1/n)/b is where phi_eq reaches its floor: the clip
    leaves the local law unchanged and keeps I = GREAT (p = 0) out of the
    filter.

    Sources: K of order 1-5 (Pailha and Pouliquen 2009 fitted K = 4.09 to
    the dilatancy of glass beads under water); the clip 0.4 is SedFoam's.
    b is the one coefficient calibrated in this project, on one case and on
    its mesh- and time-converged solution (refine 0.25 / 0.125 / 0.0625 mm,
    with the steady state free of the time step: validation/formulations,
    "The steady state and the time step"): 0.9 makes row 1 of Table I of
    Zhou et al. (2019) (cylinder L 60, bottom disk D 10 mm, d 538 um, top
    open, no air) discharge at Eq. (1)'s Q0 (+0.3 %; b 0.8 and 0.95 give
    +3.1 and -1.0 %, the crossing is 0.91; the 0.8 of before was read off
    meshes whose fine end the time-step defect had lowered; SedFoam's
    default 0.31 gives about +17 %).
    Everything else is predicted with it unchanged:
    validation/formulations.

SourceFiles
    PailhaPouliquen.C

\*---------------------------------------------------------------------------*/

#ifndef dilatancyModels_PailhaPouliquen_H
#define dilatancyModels_PailhaPouliquen_H

#include "dilatancyModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace dilatancyModels
{

/*---------------------------------------------------------------------------*\
                       Class PailhaPouliquen Declaration
\*---------------------------------------------------------------------------*/

class PailhaPouliquen
:
    public dilatancyModel
{
    // Private Data

        //- Dilatancy constant
        scalar K_;

        //- Slope of the equilibrium law
        scalar b_;

        //- Exponent of b I in the equilibrium law (1: SedFoam's)
        scalar n_;

        //- Floor of the packing
        scalar phiMin_;

        //- Ceiling of the packing
        scalar phiMax_;

        //- Clip of tan(psi)
        scalar tanPsiMax_;


public:

    //- Runtime type information
    TypeName("PailhaPouliquen");


    // Constructors

        //- Construct from the granular properties and the bulk packing
        PailhaPouliquen(const dictionary& dict, const scalar phib);


    //- Destructor
    virtual ~PailhaPouliquen() = default;


    // Member Functions

        virtual bool active() const { return true; }
        virtual wordList coeffNames() const
        {
            wordList names(dilatancyModel::coeffNames());
            names.append
            (
                wordList({"K", "b", "n", "phiMin", "phiMax", "tanPsiMax"})
            );
            return names;
        }
        virtual scalar phiMin() const { return phiMin_; }
        virtual scalar phiMax() const { return phiMax_; }

        virtual scalar phiEq(const scalar I) const;
        virtual scalar ISaturation() const;
        virtual scalar tanPsi(const scalar phi, const scalar I) const;
        virtual scalar dTanPsiDphi(const scalar phi, const scalar I) const;
        virtual scalar dTanPsidI(const scalar phi, const scalar I) const;
        virtual void writeData(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace dilatancyModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
