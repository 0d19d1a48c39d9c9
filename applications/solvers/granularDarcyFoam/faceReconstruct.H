// fvc::reconstruct with the mesh's part computed once: for a face field
// ssf, inv(sum_f SfHat Sf) & sum_f SfHat ssf (fvcReconstruct.C), whose
// inverse tensor depends on the (static) mesh only: computed once here
// instead of in each of the three calls a step (UEqn.H, pEqn.H twice).
// The same operations in the same order: bit for bit fvc::reconstruct
// (validation/timeToAnswer, "Where a step goes").
const surfaceVectorField reconstructSfHat
(
    "reconstructSfHat", mesh.Sf()/mesh.magSf()
);
const volTensorField reconstructInvSf
(
    "reconstructInvSf", inv(fvc::surfaceSum(reconstructSfHat*mesh.Sf()))
);
auto faceReconstruct = [&](const surfaceScalarField& ssf)
{
    tmp<volVectorField> trecon
    (
        new volVectorField
        (
            IOobject
            (
                "volIntegrate(" + ssf.name() + ')',
                ssf.instance(),
                mesh,
                IOobject::NO_READ,
                IOobject::NO_WRITE
            ),
            reconstructInvSf & fvc::surfaceSum(reconstructSfHat*ssf),
            extrapolatedCalculatedFvPatchVectorField::typeName
        )
    );
    trecon.ref().correctBoundaryConditions();
    return trecon;
};
