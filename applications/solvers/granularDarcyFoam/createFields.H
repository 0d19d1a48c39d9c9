// ---------------------------------------------------------------------------
// Fields and models of granularDarcyFoam
// ---------------------------------------------------------------------------

Info<< "Reading field p_rgh\n" << endl;
volScalarField p_rgh
(
    IOobject("p_rgh", runTime.timeName(), mesh,
        IOobject::MUST_READ, IOobject::AUTO_WRITE),
    mesh
);

Info<< "Reading field U\n" << endl;
volVectorField U
(
    IOobject("U", runTime.timeName(), mesh,
        IOobject::MUST_READ, IOobject::AUTO_WRITE),
    mesh
);

#include "createPhi.H"

Info<< "Reading field alpha.grains\n" << endl;
volScalarField alpha1
(
    IOobject("alpha.grains", runTime.timeName(), mesh,
        IOobject::MUST_READ, IOobject::AUTO_WRITE),
    mesh
);
volScalarField alpha2("alpha.air", scalar(1) - alpha1);


// Granular medium -------------------------------------------------------------

Info<< "Reading granularProperties\n" << endl;
IOdictionary granularProperties
(
    IOobject("granularProperties", runTime.constant(), mesh,
        IOobject::MUST_READ_IF_MODIFIED, IOobject::NO_WRITE)
);

const dimensionedScalar phib
(
    checkedEntries::get(granularProperties, "phib", dimless,
        checkedEntries::fraction())
);

autoPtr<granularViscosityModel> rheology
(
    granularViscosityModel::New(granularProperties)
);
rheology->writeData(Info);

const dimensionedScalar rhoG("rhoG", phib*rheology->rhoP());
Info<< "    bulk density phib rhoP = " << rhoG.value() << " kg/m3" << nl;

// Quasi-2D wall friction, Eq. (14): f_w = -2 muW p u/(W |u|), from the
// optional wallFriction { W; muW; } (libgranularMixture)
const quasi2DWallFriction wallFriction(granularProperties);
wallFriction.writeData(Info);


// Pore gas ------------------------------------------------------------------------

Info<< "Reading gasProperties\n" << endl;
IOdictionary gasProperties
(
    IOobject("gasProperties", runTime.constant(), mesh,
        IOobject::MUST_READ_IF_MODIFIED, IOobject::NO_WRITE)
);

// none, Darcy or Forchheimer: the pore pressure pf, its mobility and its
// equation (libporeGasModels)
autoPtr<poreGasModel> gas
(
    poreGasModel::New(mesh, gasProperties, rheology->d(), phib.value())
);
gas->writeData(Info);
const volScalarField& pf = gas->pf();


// Granular phase ------------------------------------------------------------------

// The packing of the grains: the incompressible continuum or a dilatant
// formulation, with the mixture density and its mass flux
// (libgranularPhaseModels)
autoPtr<granularPhaseModel> grains
(
    granularPhaseModel::New
    (
        alpha1, phi, rheology(), granularProperties, phib, gas->rhoF()
    )
);
grains->writeData(Info);


// Mixture ---------------------------------------------------------------------

const volScalarField& rho = grains->rho();
const surfaceScalarField& rhoPhi = grains->rhoPhi();

// The granular volume flux actually used by MULES (for exact mass balances)
surfaceScalarField alphaPhi0
(
    IOobject("alphaPhi0.grains", runTime.timeName(), mesh,
        IOobject::NO_READ, IOobject::NO_WRITE),
    phi*fvc::interpolate(alpha1)
);

#include "readGravitationalAcceleration.H"
#include "readhRef.H"
#include "gh.H"

volScalarField p
(
    IOobject("p", runTime.timeName(), mesh,
        IOobject::NO_READ, IOobject::AUTO_WRITE),
    p_rgh + rho*gh
);

// Hydrostatic start: p = rhoG |g| (z_s - z) in the grains, below the highest
// granular cell centre z_s, unless p_rgh was read from a restart time
// (granularHydrostatics.H)
const bool hydrostaticStart
(
    pimple.dict().getOrDefault<bool>("hydrostaticInitialisation", true)
 && runTime.timeIndex() == 0
 && runTime.startTime().value() == runTime.time().value()
 && !IOobject("p", runTime.timeName(), mesh).typeHeaderOk<volScalarField>(true)
);
if (hydrostaticStart)
{
    // p = rhoG |g| (z_s - z) alpha (libgranularMixture)
    const scalar hs = granularHydrostatics::pressure(p, alpha1, g, rhoG);
    p_rgh = p - rho*gh;
    p == p_rgh + rho*gh;
    Info<< "Hydrostatic initialisation below the fill height "
        << hs << " m" << nl;
}

label pRefCell = 0;
scalar pRefValue = 0.0;
setRefCell(p, p_rgh, pimple.dict(), pRefCell, pRefValue);
if (p_rgh.needReference())
{
    p += dimensionedScalar("p", p.dimensions(),
        pRefValue - getRefCellValue(p, pRefCell));
    p_rgh = p - rho*gh;
}

mesh.setFluxRequired(p_rgh.name());
mesh.setFluxRequired(alpha1.name());


// Rheology fields ---------------------------------------------------------------

volScalarField eta
(
    IOobject("eta", runTime.timeName(), mesh,
        IOobject::NO_READ, IOobject::AUTO_WRITE),
    mesh,
    dimensionedScalar(dimDynamicViscosity, Zero),
    zeroGradientFvPatchScalarField::typeName
);

volScalarField inertialNumber
(
    IOobject("I", runTime.timeName(), mesh,
        IOobject::NO_READ, IOobject::AUTO_WRITE),
    mesh,
    dimensionedScalar(dimless, Zero)
);

volScalarField illPosed
(
    IOobject("illPosed", runTime.timeName(), mesh,
        IOobject::NO_READ, IOobject::AUTO_WRITE),
    mesh,
    dimensionedScalar(dimless, Zero)
);

const pressureCouplingType pressureCouplingChoice
(
    checkedEntries::getEnumOrDefault(pressureCouplingNames, pimple.dict(),
        "pressureCoupling", pressureCouplingType::projection)
);
const word& pressureCoupling(pressureCouplingNames[pressureCouplingChoice]);
const bool projection
(
    pressureCouplingChoice == pressureCouplingType::projection
);
Info<< "Pressure coupling: " << pressureCoupling << nl;

// The transposed viscous stress div(eta grad(U)^T) (on by default; off
// only for diagnosis: it is not negligible where eta varies)
const bool viscousTransposed
(
    pimple.dict().getOrDefault<bool>("viscousTransposed", true)
);

const scalar transposeStabilisation
(
    pimple.dict().getOrDefault<scalar>("transposeStabilisation", 1)
);

// The Rhie-Chow weight of the projection's face flux, deltaT/rho, vanishes
// with the time step, and with it what keeps the collocated pressure from
// an odd-even mode.  rhieChowCourant Co_RC > 0 keeps the steady weight at
// that of the step of Courant number Co_RC (pEqn.H); 0, the default: the
// projection as before
const scalar rhieChowCourant
(
    checkedEntries::getOrDefault
    (
        pimple.dict(), "rhieChowCourant", dimless, 0,
        checkedEntries::nonNegative()
    ).value()
);
if (rhieChowCourant > 0)
{
    if (!projection)
    {
        FatalIOErrorInFunction(pimple.dict())
            << "Entry 'rhieChowCourant' = " << rhieChowCourant
            << " in dictionary " << pimple.dict().name() << " is for"
            << " pressureCoupling projection, not " << pressureCoupling
            << ": valid value with " << pressureCoupling << " is 0"
            << exit(FatalIOError);
    }
    Info<< "Rhie-Chow weight of the projection: at least the time step of"
        << " Courant number " << rhieChowCourant << " (rhieChowCourant),"
        << " on the internal faces and the pressure-given patches" << nl;
}


// Alpha controls
const dictionary& alphaControls = mesh.solverDict(alpha1.name());
const label nAlphaSubCycles(alphaControls.getOrDefault<label>("nAlphaSubCycles", 1));
const scalar cAlpha(alphaControls.getOrDefault<scalar>("cAlpha", 1));
const dimensionedScalar deltaN
(
    "deltaN", 1e-8/cbrt(average(mesh.V()))
);


#include "createFvOptions.H"
