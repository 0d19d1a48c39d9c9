// ---------------------------------------------------------------------------
// Start-up checks of granularDarcyFoam, after createFields.H and before the
// first time step; each stops with a fatal error naming the file, the
// keyword or field, the value and what is valid:
//  - unknown keywords in constant/granularProperties, constant/gasProperties
//    and their sub-dictionaries (with the nearest valid name);
//  - alpha.grains outside [0, 1] beyond round-off;
//  - a grain not smaller than the silo or than the orifice patch.
// ---------------------------------------------------------------------------

{
    // Keywords of granularProperties: the rheology library's, the solver's
    // (phib, wallFriction) and the dilatancy model's selector and Coeffs
    wordList granularKeys(rheology->keywords());
    granularKeys.append
    (
        wordList({"phib", quasi2DWallFriction::dictName(), "dilatancyModel"})
    );
    const word dilatancyName
    (
        granularProperties.getOrDefault<word>("dilatancyModel", "none")
    );
    if (dilatancyName != "none")
    {
        granularKeys.append(dilatancyName + "Coeffs");
    }
    // A siloCase case #includes system/siloParameters into its
    // dictionaries: those entries are the case's parameters (macros), not
    // misspelt keywords
    wordList parameterKeys;
    {
        const fileName parFile(runTime.system()/"siloParameters");
        // globalPath: in a parallel run path() is processorN/, which has no
        // system/ (the IOdictionary reads the case's own)
        if (isFile(runTime.globalPath()/parFile))
        {
            IOdictionary siloParameters
            (
                IOobject("siloParameters", runTime.system(), mesh,
                    IOobject::MUST_READ, IOobject::NO_WRITE, false)
            );
            parameterKeys = siloParameters.toc();
        }
    }
    granularKeys.append(parameterKeys);
    checkedEntries::checkKeywords(granularProperties, granularKeys);
    if (granularProperties.isDict(quasi2DWallFriction::dictName()))
    {
        checkedEntries::checkKeywords
        (
            granularProperties.subDict(quasi2DWallFriction::dictName()),
            quasi2DWallFriction::coeffNames()
        );
    }

    // Keywords of gasProperties: the solver's and the permeability model's
    wordList gasKeys
    ({
        "rhoF", "etaF", "gasModel", "zetaInf", "nForchheimerIter",
        "ForchheimerTolerance", "minForchheimerIter", "analytical"
    });
    gasKeys.append(permeabilityModel::keywords(gasProperties));
    gasKeys.append(parameterKeys);
    checkedEntries::checkKeywords(gasProperties, gasKeys);
    if (gasProperties.isDict("analytical"))
    {
        wordList analyticalKeys(siloFlowModel::keywords);
        analyticalKeys.append(wordList({"Qair", "scale"}));  // scale: gasStartup.H
        checkedEntries::checkKeywords
        (
            gasProperties.subDict("analytical"), analyticalKeys
        );
    }
}

{
    // alpha.grains in [0, 1].  A field given by the user (no uniform/time
    // in the start directory: setFields, an edited 0/) must be within
    // round-off (1e-6), so 1.0001 or 1.5 stop.  A field the solver wrote
    // is allowed MULES's own overshoot, measured up to 1e-5 on the 2D silo
    // (validation/killRestart), with a margin: 1e-3.
    const bool solverWritten
    (
        isFile(runTime.timePath()/"uniform"/"time")
    );
    const scalar tol = solverWritten ? 1e-3 : 1e-6;
    label nBad = 0;
    scalar badMin = GREAT, badMax = -GREAT;
    auto inspect = [&](const scalar a)
    {
        if (!(a >= -tol && a <= 1 + tol))
        {
            ++nBad;
            badMin = min(badMin, a);
            badMax = max(badMax, a);
        }
    };
    for (const scalar a : alpha1.primitiveField()) { inspect(a); }
    forAll(alpha1.boundaryField(), patchi)
    {
        for (const scalar a : alpha1.boundaryField()[patchi]) { inspect(a); }
    }
    reduce(nBad, sumOp<label>());
    reduce(badMin, minOp<scalar>());
    reduce(badMax, maxOp<scalar>());
    if (nBad)
    {
        FatalErrorInFunction
            << "Field alpha.grains in " << alpha1.objectPath() << " has "
            << nBad << " values outside the valid range [0, 1] (beyond a"
            << " tolerance of " << tol
            << (solverWritten ? " for a field the solver wrote" : "")
            << "): from " << badMin << " to "
            << badMax << " (min " << gMin(alpha1.primitiveField()) << ", max "
            << gMax(alpha1.primitiveField()) << " in the cells)."
            << " Check setFieldsDict (defaultFieldValues, regions) or the"
            << " start time's alpha.grains" << exit(FatalError);
    }
}

{
    // The grain against the silo and the orifice.  Widths are measured in
    // the solved directions; in an axisymmetric wedge the radial extent is
    // a radius and counts twice.
    // geometricD: a wedge's tangential direction is solved but has no extent
    const Vector<label>& solD = mesh.geometricD();
    vector axis(Zero);
    bool wedge = false;
    forAll(mesh.boundaryMesh(), patchi)
    {
        const polyPatch& pp = mesh.boundaryMesh()[patchi];
        if (isA<wedgePolyPatch>(pp))
        {
            wedge = true;
            axis = refCast<const wedgePolyPatch>(pp).axis();
        }
    }
    auto width = [&](const boundBox& bb, const label cmpt)
    {
        const scalar w = bb.span()[cmpt];
        return (wedge && mag(axis[cmpt]) < 0.5) ? 2*w : w;
    };

    const scalar d = rheology->d().value();
    const boundBox meshBb(mesh.points(), true);
    scalar siloWidth = GREAT;
    for (direction cmpt = 0; cmpt < vector::nComponents; ++cmpt)
    {
        if (solD[cmpt] == 1)
        {
            siloWidth = min(siloWidth, width(meshBb, cmpt));
        }
    }
    if (!(d < siloWidth))
    {
        FatalIOErrorInFunction(granularProperties)
            << "Entry 'd' = " << d << " m in " << granularProperties.name()
            << ": the grain is not smaller than the silo, whose narrowest"
            << " width in the mesh is " << siloWidth << " m (bounding box "
            << meshBb << "); valid range (0, " << siloWidth << ")"
            << exit(FatalIOError);
    }

    const label orificei = mesh.boundaryMesh().findPatchID("orifice");
    if (orificei >= 0)
    {
        const polyPatch& pp = mesh.boundaryMesh()[orificei];
        const boundBox bb(pp.localPoints(), true);
        vector nSum(sum(pp.faceAreas()));
        reduce(nSum, sumOp<vector>());
        // Narrowest width across the orifice: the solved directions other
        // than the one closest to the patch normal
        label normalCmpt = 0;
        for (direction cmpt = 1; cmpt < vector::nComponents; ++cmpt)
        {
            if (mag(nSum[cmpt]) > mag(nSum[normalCmpt])) { normalCmpt = cmpt; }
        }
        scalar orificeWidth = GREAT;
        for (direction cmpt = 0; cmpt < vector::nComponents; ++cmpt)
        {
            if (solD[cmpt] == 1 && cmpt != normalCmpt)
            {
                orificeWidth = min(orificeWidth, width(bb, cmpt));
            }
        }
        if (orificeWidth < GREAT && !(d < orificeWidth))
        {
            FatalIOErrorInFunction(granularProperties)
                << "Entry 'd' = " << d << " m in "
                << granularProperties.name() << ": the grain is not smaller"
                << " than the orifice (patch orifice, width "
                << orificeWidth << " m); valid range (0, " << orificeWidth
                << ")" << exit(FatalIOError);
        }
    }
}

// ************************************************************************* //
