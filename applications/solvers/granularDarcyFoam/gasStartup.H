// Start-up statement of the size of the Darcy and Forchheimer terms, N_v and
// N_i of Eq. (22), from the analytical model when gasProperties has an
// 'analytical' sub-dictionary (siloFlowModel keywords and Qair [m3/s])
if (gasProperties.found("analytical"))
{
    dictionary adict(gasProperties.subDict("analytical"));
    if (!adict.found("d")) { adict.add("d", rheology->d().value()); }
    if (!adict.found("phib")) { adict.add("phib", phib.value()); }
    if (!adict.found("rhoP")) { adict.add("rhoP", rheology->rhoP().value()); }
    if (!adict.found("rhoF")) { adict.add("rhoF", rhoAir.value()); }
    if (!adict.found("etaF")) { adict.add("etaF", etaAir.value()); }
    const siloFlowModel model(adict);
    const scalar Qair = adict.getOrDefault<scalar>("Qair", 0);
    const siloFlowModel::result r = model.solve(Qair);
    Info<< nl << "Analytical model (Zhou et al. 2019, Eq. 23) for this case:"
        << nl << "    N_v " << r.Nv << ", N_i " << r.Ni << ", Q0 " << r.Q0
        << " kg/s, Q(Qair = " << Qair << " m3/s) " << r.Q << " kg/s" << nl
        << "    " << siloFlowModel::regime(r).c_str() << nl;
    if (!gasCoupled && r.Nv > 0.05)
    {
        Info<< "    Note: gasModel none, but N_v = " << r.Nv
            << " says the gas changes Q by more than a few % (closed or"
            << " injected top): consider gasModel Darcy" << nl;
    }
    if (gasModel == "Forchheimer" && mag(r.QDarcy - r.Q) < 0.01*r.Q)
    {
        Info<< "    Note: Darcy would give Q within 1 %: gasModel Darcy is"
            << " enough and cheaper (one linear solve per step)" << nl;
    }
    if (gasModel == "Darcy" && mag(r.QDarcy - r.Q) > 0.05*r.Q)
    {
        Info<< "    Note: the Forchheimer term changes Q by "
            << 100*mag(r.QDarcy - r.Q)/r.Q << " %: consider gasModel"
            << " Forchheimer" << nl;
    }
    Info<< endl;
}
