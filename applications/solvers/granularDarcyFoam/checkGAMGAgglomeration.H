// The GAMG solves of this solver share one agglomeration: OpenFOAM (v1912)
// keeps one GAMGAgglomeration per mesh, made by the first GAMG solve of the
// run (pf's in the first time step when the gas is coupled, p_rgh's
// otherwise), and every later GAMG solve uses it whatever its own
// nCellsInCoarsestLevel, agglomerator, mergeLevels or processorAgglomerator.
// A case whose entries disagree gets the first solve's settings everywhere
// without a word; this says so at the start of the run.
{
    const dictionary& solvers = mesh.solutionDict().subDict("solvers");

    // the entries this solver looks up, in the order they are first solved
    DynamicList<word> names;
    if (dilatant)
    {
        names.append("Inonlocal");   // the dilatancy's filtered I, if used
    }
    if (gasCoupled)
    {
        names.append("pf");
        names.append("pfFinal");
    }
    names.append("U");
    names.append("UFinal");
    names.append("p_rgh");
    names.append("p_rghFinal");

    // the agglomeration controls of an entry that uses GAMG (as its solver
    // or its preconditioner), with v1912's defaults
    auto agglomeration = [](const dictionary& d, string& controls) -> bool
    {
        const dictionary* aggDict = nullptr;
        if (d.getOrDefault<word>("solver", word::null) == "GAMG")
        {
            aggDict = &d;
        }
        else if (d.isDict("preconditioner"))
        {
            const dictionary& pd = d.subDict("preconditioner");
            if (pd.getOrDefault<word>("preconditioner", word::null) == "GAMG")
            {
                aggDict = &pd;
            }
        }
        if (!aggDict)
        {
            return false;
        }
        OStringStream os;
        os  << "nCellsInCoarsestLevel "
            << aggDict->getOrDefault<label>("nCellsInCoarsestLevel", 10)
            << ", agglomerator "
            << aggDict->getOrDefault<word>("agglomerator", "faceAreaPair")
            << ", mergeLevels "
            << aggDict->getOrDefault<label>("mergeLevels", 1);
        if (aggDict->found("processorAgglomerator"))
        {
            os  << ", processorAgglomerator "
                << aggDict->get<word>("processorAgglomerator");
        }
        controls = os.str();
        return true;
    };

    word firstName;
    string firstControls;
    DynamicList<word> differing;
    DynamicList<string> differingControls;
    for (const word& name : names)
    {
        if (!solvers.found(name) || !solvers.isDict(name))
        {
            continue;
        }
        string controls;
        if (!agglomeration(solvers.subDict(name), controls))
        {
            continue;
        }
        if (firstName.empty())
        {
            firstName = name;
            firstControls = controls;
        }
        else if (controls != firstControls)
        {
            differing.append(name);
            differingControls.append(controls);
        }
    }

    if (differing.size())
    {
        OStringStream msg;
        msg << "system/fvSolution: the GAMG solves share one agglomeration"
            << " (OpenFOAM builds one per mesh, at the first GAMG solve of"
            << " the run). " << firstName << "'s (" << firstControls.c_str()
            << ") is used for";
        forAll(differing, i)
        {
            msg << (i ? "," : "") << ' ' << differing[i] << " (which asks for "
                << differingControls[i].c_str() << ")";
        }
        msg << ". Give these entries the same agglomeration keywords.";
        WarningInFunction << msg.str().c_str() << endl;
    }
}
