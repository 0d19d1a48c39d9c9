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
    Foam::dilatancyModel

Group
    grpGranularDilatancyModels

Description
    Abstract base class of the dilatancy (variable packing) models of the
    granular phase.

    The granular region (alpha = 1) carries a packing fraction phi, the
    solid volume per volume of the region.  The solver transports the
    solid fraction c = alpha phi conservatively,

    \f[
        \ddt{c} + \div(c u) = 0,
    \f]

    and takes from the model the velocity divergence of the granular
    region (the dilation rate) of the Roux-Radjai / Pailha-Pouliquen rate
    form,

    \f[
        \div u_p = |\dot\gamma| \tan\psi, \qquad
        \tan\psi = \mathrm{clip}(K (\phi - \phi_{eq}(I)), \pm\tan\psi_{max}),
    \f]

    so that phi relaxes towards its equilibrium value phi_eq(I) at a rate
    set by the shear: D phi/Dt = -phi |gammaDot| tan(psi).  Dense grains
    (phi > phi_eq) dilate, loose ones compact.  The same divergence is the
    source of the pore-pressure equation, div(K grad p_f) = div(u_p): a
    dilating bed draws gas in, a compacting one expels it.

    The model \c none keeps the incompressible continuum of Zhou et al.
    (2019): phi = phib everywhere and no dilation.

Usage
    In constant/granularProperties:
    \verbatim
    dilatancyModel  PailhaPouliquen;    // or none (default)
    PailhaPouliquenCoeffs
    {
        K           4;
        b           0.7;
        phiMin      0.3;
    }
    \endverbatim

See also
    Foam::dilatancyModels::none
    Foam::dilatancyModels::PailhaPouliquen

SourceFiles
    dilatancyModel.C
    dilatancyModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef dilatancyModel_H
#define dilatancyModel_H

#include "dictionary.H"
#include "dimensionedScalar.H"
#include "volFields.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class dilatancyModel Declaration
\*---------------------------------------------------------------------------*/

class dilatancyModel
{
protected:

    // Protected Data

        //- Coefficients sub-dictionary <type>Coeffs (empty for none)
        dictionary coeffs_;

        //- Bulk (static) packing fraction of the granular region
        scalar phib_;

        //- Time constant of the lag of the imposed dilation [s]
        scalar relaxationTime_;

        //- Is the dilation the source of the pore-pressure equation?
        bool poreGasSource_;

        //- Is the dilation rate linearly implicit in the packing?
        //  (implicitRate, default yes; no only to study the time step's
        //  part in it)
        bool implicitRate_;

        //- Where the linearisation enters (implicitRateForm): lag (the
        //  default) divides the lag's weight w by 1 + w deltaT k, k =
        //  |gammaDot| phi dtan(psi)/dphi, so that a steady state does not
        //  depend on deltaT; target divides the target rate by
        //  1 + deltaT k (the scheme before: its steady state carries a
        //  relative error of order deltaT k, the Courant number at the
        //  orifice rim)
        bool implicitTarget_;

        //- Share of the dilation the gas sees (permeabilityDilation; 0
        //  with localPermeability no)
        scalar permeabilityDilation_;

        //- Length of the grain-scale (Helmholtz) filter of the inertial
        //  number of the rate law [m]; 0: local (no filter)
        scalar nonlocalLength_;

        //- Viscosity zeta [Pa s] of the separation of grains in tension:
        //  where p < 0 they dilate at alpha (-p)/zeta; 0: off
        scalar tensionViscosity_;


public:

    //- Runtime type information
    TypeName("dilatancyModel");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            dilatancyModel,
            dictionary,
            (const dictionary& dict, const scalar phib),
            (dict, phib)
        );


    // Constructors

        //- Construct from the granular properties and the bulk packing
        dilatancyModel
        (
            const word& type,
            const dictionary& dict,
            const scalar phib
        );

        //- No copy construct
        dilatancyModel(const dilatancyModel&) = delete;

        //- No copy assignment
        void operator=(const dilatancyModel&) = delete;


    // Selectors

        //- Select from the keyword dilatancyModel of the granular
        //  properties (default none)
        static autoPtr<dilatancyModel> New
        (
            const dictionary& dict,
            const scalar phib
        );


    //- Destructor
    virtual ~dilatancyModel() = default;


    // Member Functions

        // Access

            //- Is the packing variable (false for none)?
            virtual bool active() const = 0;

            //- Time constant of the lag with which the solver imposes the
            //  dilation rate (dilatationRelaxationTime, default 3e-3 s)
            scalar relaxationTime() const { return relaxationTime_; }

            //- Does the dilation draw gas in (div(K grad p_f) = div(u_p))?
            //  (poreGasSource, default yes; no only to study its effect)
            bool poreGasSource() const { return poreGasSource_; }

            //- Viscosity of the separation of grains in tension
            //  (tensionViscosity [Pa s], default 0: off, the continuum may
            //  carry tension as in the paper's)
            scalar tensionViscosity() const { return tensionViscosity_; }

            //- Does the gas see the local packing at all? (no with
            //  localPermeability no, i.e. permeabilityDilation 0: the bulk
            //  packing phib, only to study what the dilation does to the
            //  gas)
            bool localPermeability() const
            {
                return permeabilityDilation_ > 0;
            }

            //- The packing whose Ergun permeability the gas sees in a cell
            //  of packing phi: phib - w (phib - phi), w =
            //  permeabilityDilation in [0, 1] (default 1: the local
            //  packing; 0: phib, = localPermeability no). A diagnosis of
            //  how much of the dilation the gas must see, not a model
            //  coefficient from the literature
            scalar permeabilityPacking(const scalar phi) const;

            //- Length of the filter of I in the rate law (nonlocalLength,
            //  default 0 m: the local I)
            scalar nonlocalLength() const { return nonlocalLength_; }

            //- Floor of the packing fraction
            virtual scalar phiMin() const = 0;

            //- Ceiling of the packing fraction
            virtual scalar phiMax() const = 0;


        // Pointwise law

            //- Equilibrium packing fraction at the inertial number I
            virtual scalar phiEq(const scalar I) const = 0;

            //- Inertial number beyond which phi_eq no longer changes (it
            //  has reached its floor); GREAT if it never saturates
            virtual scalar ISaturation() const { return GREAT; }

            //- Dilatancy angle tan(psi) at packing phi and inertial number I
            virtual scalar tanPsi(const scalar phi, const scalar I) const = 0;

            //- Its derivative with respect to phi at fixed I
            virtual scalar dTanPsiDphi(const scalar phi, const scalar I)
            const = 0;

            //- The derivative of tan(psi) with respect to I at fixed phi
            //  (zero where tan(psi) is clipped or phi_eq at its floor);
            //  default 0: a law that does not give it is not linearised
            virtual scalar dTanPsidI(const scalar phi, const scalar I) const
            {
                return 0;
            }

            //- The derivative of the dilation rate of dilatationRate
            //  with respect to the pressure p [1/(s Pa)] through I(p),
            //  dI/dp = -I/(2 p): the sensitivity the pressure equation
            //  takes implicitly (zero where p <= 0)
            scalar dDilatationRatedp
            (
                const scalar gammaDot,
                const scalar phi,
                const scalar I,
                const scalar p,
                const scalar deltaT
            ) const;

            //- Dilation rate div(u_p) [1/s] over a time step deltaT:
            //  |gammaDot| tan(psi); with implicitRateForm target divided
            //  by 1 + deltaT k (rateStiffness), so that one step cannot
            //  carry phi past phi_eq (with lag, the default, the
            //  linearisation is in implicitLagWeight instead)
            scalar dilatationRate
            (
                const scalar gammaDot,
                const scalar phi,
                const scalar I,
                const scalar deltaT
            ) const;

            //- k = |gammaDot| phi max(dtan(psi)/dphi, 0) [1/s], the rate
            //  at which the dilation rate answers the packing it changes
            //  (D phi/Dt = -phi div(u_p)); 0 with implicitRate no
            scalar rateStiffness
            (
                const scalar gammaDot,
                const scalar phi,
                const scalar I
            ) const;

            //- The weight of the lagged update D += w' (S - D) linearly
            //  implicit in the packing: with the target S(phi) and phi
            //  moved by -deltaT phi (D_new - D), D_new - D = w (S - D -
            //  deltaT k (D_new - D)), so w' = w/(1 + w deltaT k).  A
            //  steady state is D = S whatever deltaT.  w itself with
            //  implicitRate no or implicitRateForm target
            scalar implicitLagWeight
            (
                const scalar w,
                const scalar gammaDot,
                const scalar phi,
                const scalar I,
                const scalar deltaT
            ) const;

            //- implicitLagWeight of every cell, in place
            void implicitLagWeight
            (
                scalarField& w,
                const volScalarField& gammaDot,
                const volScalarField& phi,
                const volScalarField& I,
                const scalar deltaT
            ) const;

            //- Packing phi = c/alpha of a cell, bounded to [phiMin, phiMax];
            //  phib where alpha is below alphaMin (no grains)
            scalar packing
            (
                const scalar c,
                const scalar alpha,
                const scalar alphaMin = 1e-3
            ) const;


        // Fields

            //- Bounded packing field phi from the solid fraction c and the
            //  granular region fraction alpha
            void packing
            (
                const volScalarField& c,
                const volScalarField& alpha,
                volScalarField& phi
            ) const;

            //- Equilibrium packing field phi_eq(I)
            tmp<volScalarField> phiEq(const volScalarField& I) const;

            //- The inertial number the rate law sees: I itself (a reference
            //  to it, which must outlive the result), or with a
            //  nonlocalLength l > 0 the solution I_l of the Helmholtz
            //  filter I_l - l^2 laplacian(I_l) = min(I, ISaturation())
            //  (zero gradient on the walls and openings; linear solver
            //  Inonlocal of system/fvSolution)
            tmp<volScalarField> rateLawI(const volScalarField& I) const;

            //- Dilation rate of the granular share of a cell over a time
            //  step, alpha div(u_p) [1/s]: the mixture divergence
            tmp<volScalarField> dilatationRate
            (
                const volScalarField& gammaDot,
                const volScalarField& phi,
                const volScalarField& I,
                const volScalarField& alpha,
                const scalar deltaT
            ) const;


        //- Names of the coefficients the model reads from <type>Coeffs
        virtual wordList coeffNames() const
        {
            return wordList
            (
                {
                    "dilatationRelaxationTime", "poreGasSource",
                    "implicitRate", "implicitRateForm",
                    "localPermeability", "permeabilityDilation",
                    "nonlocalLength", "tensionViscosity"
                }
            );
        }

        //- Print the model and its coefficients
        virtual void writeData(Ostream& os) const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
