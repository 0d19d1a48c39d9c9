// Pore (gas) pressure: div(K grad pf) = 0, K = 2/(a + sqrt(a^2 + 4 b |grad pf|))
// with the bed's Ergun/Darcy coefficients a, b in the grains and a/zetaInf,
// b/zetaInf in the air, blended harmonically by alpha (resistances in
// series).  With a dilatancy model a, b are those of the local packing
// phi (kappa_v(phi), kappa_i(phi)) and the dilation of the grains is the
// source: div(K grad pf) = div(u_p).  Darcy: one linear solve.  Forchheimer: Picard iterations on K
// until the new gradient changes K by less than ForchheimerTolerance.
if (gasCoupled)
{
    const scalar aBed = drag->a(phib.value());
    const scalar bBed = forchheimer ? drag->b(phib.value()) : 0;

    label iter = 0;
    scalar dK = GREAT;
    scalar residual = 0;
    for (iter = 1; iter <= (forchheimer ? nPfIter : 1); ++iter)
    {
        const volVectorField gradPf(fvc::grad(pf));
        scalar maxDK = 0;
        forAll(Kpf, celli)
        {
            const scalar G = mag(gradPf[celli]);
            scalar aCell = aBed, bCell = bBed;
            if (dilatant && dilatancy->localPermeability())
            {
                const scalar phiC =
                    dilatancy->permeabilityPacking(packingPtr()[celli]);
                aCell = drag->a(phiC);
                bCell = forchheimer ? drag->b(phiC) : 0;
            }
            const scalar Kbed = ForchheimerDrag::mobility(aCell, bCell, G);
            // the air keeps the bed's (phib) coefficients over zetaInf
            const scalar Kair =
                ForchheimerDrag::mobility(aBed/zetaInf, bBed/zetaInf, G);
            const scalar Knew =
                ForchheimerDrag::blendedMobility(Kbed, Kair, alpha1[celli]);
            // Picard residual: K at this step's coefficients (alpha, phi)
            // with the gradient it was last made from, against K with the
            // new gradient. A step whose last solve left the gradient
            // consistent with K to the tolerance needs one solve, however
            // much the grains moved (with minForchheimerIter 1). After the
            // first pass the coefficients are those Kpf was made with.
            const scalar Gused = GpfUsed[celli];
            if (Gused < 0)
            {
                maxDK = GREAT;
            }
            else if (forchheimer)
            {
                const scalar Kused =
                    iter > 1
                  ? Kpf[celli]
                  : ForchheimerDrag::blendedMobility
                    (
                        ForchheimerDrag::mobility(aCell, bCell, Gused),
                        ForchheimerDrag::mobility
                        (
                            aBed/zetaInf, bBed/zetaInf, Gused
                        ),
                        alpha1[celli]
                    );
                maxDK = max(maxDK, mag(Knew - Kused)/Knew);
            }
            GpfUsed[celli] = G;
            Kpf[celli] = Knew;
        }
        Kpf.correctBoundaryConditions();
        reduce(maxDK, maxOp<scalar>());

        fvScalarMatrix pfEqn
        (
            fvm::laplacian(fvc::interpolate(Kpf, "interpolate(Kpf)"), pf)
        );
        if (dilatant && dilatancy->poreGasSource())
        {
            // div(K grad pf) = div(u_p): dilating grains draw gas in
            pfEqn -= imposedDilatation();
        }
        const bool lastIter =
            !forchheimer || iter == nPfIter
         || (maxDK < pfTolerance && iter >= nPfMin);
        residual =
            pfEqn.solve
            (
                mesh.solver(pf.select(lastIter && havePfFinal))
            ).initialResidual();
        dK = maxDK;

        if (lastIter)
        {
            break;
        }
    }

    if (forchheimer)
    {
        Info<< "Pore pressure (Forchheimer): " << min(iter, nPfIter)
            << " Picard iterations, max relative change of K " << dK
            << ", initial residual " << residual << endl;
        if (dK > pfTolerance)
        {
            WarningInFunction
                << "Forchheimer iterations did not converge: max relative"
                << " change of K " << dK << " > ForchheimerTolerance "
                << pfTolerance << " after " << nPfIter << " iterations"
                << " (raise nForchheimerIter in constant/gasProperties)"
                << endl;
        }
    }
    else
    {
        Info<< "Pore pressure (Darcy): initial residual " << residual << endl;
    }
}
