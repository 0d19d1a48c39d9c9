// Courant number at the granular/air interface
scalar maxAlphaCo
(
    runTime.controlDict().getOrDefault<scalar>("maxAlphaCo", maxCo)
);
scalar alphaCoNum = 0;
if (mesh.nInternalFaces())
{
    const scalarField nearInterface
    (
        pos0(alpha1.primitiveField() - 0.01)
       *pos0(0.99 - alpha1.primitiveField())
    );
    const scalarField sumPhi
    (
        nearInterface*fvc::surfaceSum(mag(phi))().primitiveField()
    );
    alphaCoNum = 0.5*gMax(sumPhi/mesh.V().field())*runTime.deltaTValue();
}
Info<< "Interface Courant Number max: " << alphaCoNum << endl;
