// Pore-gas regime at the orifice(s), i.e. the patches where pf is fixed:
// mean normal pressure gradient, relative gas velocity |w| = K |dpf/dn|,
// particle Reynolds number and the share of the Forchheimer term, so that
// the log tells whether Darcy would do.
if (gasCoupled && runTime.writeTime())
{
    forAll(pf.boundaryField(), patchi)
    {
        const fvPatchScalarField& pfp = pf.boundaryField()[patchi];
        if (!pfp.fixesValue()) { continue; }
        const scalarField& magSf = mesh.magSf().boundaryField()[patchi];
        const scalar S = gSum(magSf);
        if (S <= 0) { continue; }
        // the packing next to the patch (phib without dilatancy)
        const scalar phiP = dilatant
          ? gSum(packingPtr().boundaryField()[patchi].patchInternalField()
               *magSf)/S
          : phib.value();
        const scalarField sn(pfp.snGrad());
        const scalarField& Kp = Kpf.boundaryField()[patchi];
        const scalar gradN = gSum(sn*magSf)/S;
        const scalar w = gSum(Kp*mag(sn)*magSf)/S;
        Info<< "Pore gas at " << pfp.patch().name() << ": mean dpf/dn "
            << gradN << " Pa/m";
        if (mag(g.value()) > SMALL)
        {
            Info<< " (" << gradN/(rhoG.value()*mag(g.value())) << " rho_b g)";
        }
        if (dilatant)
        {
            Info<< ", packing " << phiP;
        }
        Info<< ", mean |w| " << w << " m/s, Re_p "
            << drag->Rep(w) << ", inertial/viscous drag "
            << drag->ForchheimerRatio(w, phiP)
            << (forchheimer ? "" : " (not applied: gasModel Darcy)") << endl;
    }
}
