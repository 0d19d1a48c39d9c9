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

\*---------------------------------------------------------------------------*/

#include "orificeMassFlow.H"
#include "volFields.H"
#include "surfaceFields.H"
#include "IOdictionary.H"
#include "IFstream.H"
#include "OFstream.H"
#include "checkedEntries.H"
#include "addToRunTimeSelectionTable.H"

#include <cstdlib>
#include <sstream>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(orificeMassFlow, 0);
    addToRunTimeSelectionTable(functionObject, orificeMassFlow, dictionary);
}
}


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- constant/granularProperties: the registered one, else read from disk;
//  nullptr if there is none
Foam::autoPtr<Foam::dictionary> granularProperties(const Foam::fvMesh& mesh)
{
    using namespace Foam;

    const word name("granularProperties");

    if (const auto* p = mesh.time().cfindObject<IOdictionary>(name))
    {
        return autoPtr<dictionary>::New(*p);
    }
    if (const auto* p = mesh.cfindObject<IOdictionary>(name))
    {
        return autoPtr<dictionary>::New(*p);
    }

    IOobject io
    (
        name,
        mesh.time().constant(),
        mesh,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );

    if (io.typeHeaderOk<IOdictionary>(true))
    {
        return autoPtr<dictionary>::New(IOdictionary(io));
    }

    return nullptr;
}

} // End anonymous namespace


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::functionObjects::orificeMassFlow::setPatches
(
    const dictionary& dict
)
{
    patchNames_ = dict.get<wordRes>("patches");

    const polyBoundaryMesh& pbm = mesh_.boundaryMesh();

    if (patchNames_.empty())
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'patches' in dictionary " << dict.name()
            << " is empty" << nl
            << "Valid patch names: " << flatOutput(pbm.names())
            << exit(FatalIOError);
    }

    // Every entry must match at least one patch (or patch group)
    for (const wordRe& re : patchNames_)
    {
        if (pbm.patchSet(wordReList(1, re), false, true).empty())
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'patches' in dictionary " << dict.name()
                << ": no patch matches " << re << nl
                << "Valid patch names: " << flatOutput(pbm.names())
                << exit(FatalIOError);
        }
    }

    patchIDs_ = pbm.patchSet(patchNames_, false, true).sortedToc();

    for (const label patchi : patchIDs_)
    {
        if (pbm[patchi].coupled())
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'patches' in dictionary " << dict.name()
                << ": patch " << pbm[patchi].name()
                << " is coupled (type " << pbm[patchi].type()
                << "); grains cannot leave through it"
                << exit(FatalIOError);
        }
    }

    QiPatch_.setSize(patchIDs_.size(), Zero);
}


void Foam::functionObjects::orificeMassFlow::readDensity
(
    const dictionary& dict
)
{
    using namespace checkedEntries;

    // Geometric scale of the mesh to the whole silo: 360/angle for a wedge,
    // silo thickness/mesh thickness for a 2D slice (default 1)
    scale_ = getOrDefault(dict, "scale", dimless, 1, positive()).value();

    if (dict.found("rho"))
    {
        rho_ = get(dict, "rho", dimDensity, positive()).value();
        return;
    }

    autoPtr<dictionary> gp(granularProperties(mesh_));

    if (!gp.valid())
    {
        FatalIOErrorInFunction(dict)
            << "No 'rho' [kg/m3] in dictionary " << dict.name()
            << " and no constant/granularProperties to take"
            << (solidFraction_ ? " rho = rhoP" : " rho = phib*rhoP")
            << " from" << exit(FatalIOError);
    }

    const dimensionedScalar rhoP(get(gp(), "rhoP", dimDensity, positive()));

    if (solidFraction_)
    {
        // alpha is the solid volume fraction: the grain density
        rho_ = rhoP.value();
        return;
    }

    const dimensionedScalar phib(get(gp(), "phib", dimless, fraction()));

    rho_ = (phib*rhoP).value();
}


void Foam::functionObjects::orificeMassFlow::readStop
(
    const dictionary& dict
)
{
    using namespace checkedEntries;

    const dictionary* sPtr = dict.findDict("steadyStop");

    stopEnabled_ = sPtr && sPtr->getOrDefault<bool>("enabled", true);

    if (!stopEnabled_)
    {
        return;
    }

    const dictionary& sDict = *sPtr;

    stopTolerance_ =
        get(sDict, "tolerance", dimless, fraction()).value();
    stopMinWindow_ =
        get(sDict, "minWindow", dimTime, positive()).value();
    stopRestartWindow_ = sDict.getOrDefault<bool>("restartWindow", false);
}


Foam::scalar Foam::functionObjects::orificeMassFlow::asWritten
(
    const scalar v
) const
{
    // The stream settings of initStream: scientific, writePrecision_
    std::ostringstream oss;
    oss.setf(std::ios_base::scientific, std::ios_base::floatfield);
    oss.precision(writePrecision_);
    oss << v;

    return std::strtod(oss.str().c_str(), nullptr);
}


void Foam::functionObjects::orificeMassFlow::readAnalytical
(
    const dictionary& dict
)
{
    model_.clear();
    Qair_ = 0;

    const dictionary* aPtr = dict.findDict("analytical");

    if (!aPtr)
    {
        return;
    }

    dictionary aDict(*aPtr);

    Qair_ =
        checkedEntries::getOrDefault
        (
            aDict,
            "Qair",
            dimVolume/dimTime,
            0,
            checkedEntries::nonNegative()
        ).value();

    // Grain properties of the simulation unless given here
    autoPtr<dictionary> gp(granularProperties(mesh_));
    if (gp.valid())
    {
        for (const word key : {"phib", "rhoP"})
        {
            if (!aDict.found(key) && gp->found(key))
            {
                aDict.add
                (
                    gp->lookupEntry(key, keyType::LITERAL).clone(aDict).ptr()
                );
            }
        }
    }

    model_.reset(new siloFlowModel(aDict));
}


void Foam::functionObjects::orificeMassFlow::openFile()
{
    const scalar tNow = time_.value();
    const bool restarted = foundProperty("fileStartTime");

    fileStartTime_ =
        restarted ? getProperty<scalar>("fileStartTime") : tNow;
    startTime_ = fileStartTime_;

    // Rows kept from the first run's file (master only)
    DynamicList<string> headerLines;
    DynamicList<string> rows;

    scalarList t, Q, m;

    if (Pstream::master() && writeToFile_)
    {
        const scalar tFile =
            useUserTime_ ? time_.timeToUserTime(fileStartTime_)
          : fileStartTime_;

        const fileName dir(baseFileDir()/prefix_/Time::timeName(tFile));
        const fileName fName(dir/(fileName_ + ".dat"));

        mkDir(dir);

        if (restarted && isFile(fName))
        {
            // Rows more than a fraction of a time step later than the
            // restart time are dropped
            const scalar tMax =
                (useUserTime_ ? time_.timeOutputValue() : tNow)
              + 0.1*time_.timeToUserTime(time_.deltaTValue());

            DynamicList<scalar> tl, Ql, ml;

            IFstream is(fName);
            std::string line;
            while (is.good())
            {
                is.getLine(line);

                const auto first = line.find_first_not_of(" \t");
                if (first == std::string::npos)
                {
                    continue;
                }
                if (line[first] == '#')
                {
                    if (rows.empty())
                    {
                        headerLines.append(line);
                    }
                    continue;
                }

                std::istringstream iss(line);
                double ti = 0, Qi = 0, mi = 0;
                if (!(iss >> ti >> Qi >> mi))
                {
                    continue;
                }
                if (ti <= tMax)
                {
                    rows.append(line);
                    tl.append(ti);
                    Ql.append(Qi);
                    ml.append(mi);
                }
            }

            t.transfer(tl);
            Q.transfer(Ql);
            m.transfer(ml);

            Info<< type() << " " << name() << ": restart at time "
                << time_.timeName() << ", continuing " << fName
                << " (" << rows.size() << " rows kept)" << endl;
        }
        else if (restarted)
        {
            WarningInFunction
                << "Restart from time " << time_.timeName()
                << " but the file of the first run " << fName
                << " is missing: starting a new one (the steady window"
                << " will only see rows from now on)" << endl;
        }

        filePtr_.reset(new OFstream(fName));
        initStream(filePtr_());

        // Left-aligned time column, as after writeCommented()
        filePtr_().setf(ios_base::left);

        if (headerLines.empty())
        {
            writeFileHeader(filePtr_());
        }
        else
        {
            OFstream& os = filePtr_();
            for (const string& l : headerLines)
            {
                os  << l.c_str() << nl;
            }
            for (const string& l : rows)
            {
                os  << l.c_str() << nl;
            }
            os  << "# Restart at time = " << time_.timeName() << endl;
            writtenHeader_ = true;
        }
    }

    Pstream::scatter(t);
    Pstream::scatter(Q);
    Pstream::scatter(m);

    tHist_ = t;
    QHist_ = Q;
    mHist_ = m;
}


Foam::scalar Foam::functionObjects::orificeMassFlow::mass
(
    const volScalarField& alpha
) const
{
    return scale_*rho_*gSum(alpha.primitiveField()*mesh_.V().field());
}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

void Foam::functionObjects::orificeMassFlow::writeFileHeader(Ostream& os)
{
    writeHeader(os, "Granular mass flow out through patches");
    writeHeaderValue
    (
        os,
        "Patches",
        flatOutput(wordList(mesh_.boundaryMesh().names(), patchIDs_))
    );
    writeHeaderValue(os, "Bulk density rho [kg/m3]", rho_);
    writeHeaderValue(os, "Mesh-to-silo scale [-]", scale_);
    writeHeaderValue(os, "Granular volume fraction", alphaName_);
    writeHeaderValue(os, "Granular flux", alphaPhiName_);
    writeHeader
    (
        os,
        "Qi: rho*alphaPhi summed over the patches, positive out;"
        " discharged: sum Qi*deltaT"
    );
    writeHeader
    (
        os,
        "balanceError: (remaining + outflow through all patches"
        " - initial)/initial; otherOutflow: through the other patches"
    );
    writeHeader
    (
        os,
        "Restart: rows later than the restart time are dropped and"
        " the record continues in this file"
    );

    writeCommented(os, "Time");
    writeTabbed(os, "Qi[kg/s]");
    writeTabbed(os, "discharged[kg]");
    writeTabbed(os, "remaining[kg]");
    writeTabbed(os, "balanceError[-]");
    writeTabbed(os, "otherOutflow[kg/s]");

    if (patchIDs_.size() > 1)
    {
        for (const label patchi : patchIDs_)
        {
            writeTabbed
            (
                os,
                "Q_" + mesh_.boundaryMesh()[patchi].name() + "[kg/s]"
            );
        }
    }

    os  << endl;

    writtenHeader_ = true;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::orificeMassFlow::orificeMassFlow
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    writeFile(mesh_, name, typeName, false),
    patchNames_(),
    patchIDs_(),
    alphaName_("alpha.grains"),
    alphaPhiName_("alphaPhi0.grains"),
    phiName_("phi"),
    rho_(0),
    scale_(1),
    steadyTolerance_(0.1),
    steadyAveraging_(0.05),
    stopEnabled_(false),
    stopTolerance_(0.005),
    stopMinWindow_(0),
    stopRestartWindow_(false),
    runStartTime_(runTime.value()),
    stopped_(false),
    stopTime_(0),
    steadySince_(GREAT),
    lastStop_{false, false, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0},
    alphaGiven_(false),
    alphaPhiGiven_(false),
    solidFraction_(false),
    lastWriteIndex_(-1),
    model_(),
    Qair_(0),
    fallbackReported_(false),
    M0_(getProperty<scalar>("M0", -1)),
    discharged_(getProperty<scalar>("discharged", 0)),
    totalOut_(getProperty<scalar>("totalOut", 0)),
    lastTimeIndex_(runTime.timeIndex()),
    fileStartTime_(runTime.value()),
    Qi_(0),
    QiPatch_(),
    otherQ_(0),
    remaining_(0),
    balanceError_(0)
{
    writeToFile_ = true;

    // The state at 17 significant digits, whatever the case's
    // writePrecision (the scalar entries above are rounded to it)
    if (foundProperty("exactState"))
    {
        std::istringstream iss(getProperty<string>("exactState", string()));
        double M0 = 0, md = 0, mo = 0;
        if (iss >> M0 >> md >> mo)
        {
            M0_ = M0;
            discharged_ = md;
            totalOut_ = mo;
        }
    }

    read(dict);

    openFile();

    if (M0_ < 0)
    {
        if (const auto* alphaPtr = mesh_.findObject<volScalarField>(alphaName_))
        {
            remaining_ = mass(*alphaPtr);
        }
    }
    else
    {
        Info<< type() << " " << name << ": restart with initial mass "
            << M0_ << " kg, discharged " << discharged_ << " kg" << endl;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::orificeMassFlow::read(const dictionary& dict)
{
    if (!fvMeshFunctionObject::read(dict) || !writeFile::read(dict))
    {
        return false;
    }

    setPatches(dict);

    // Defaults: the solid volume fraction and flux of a variable packing
    // (grainFraction, grainPhi0, with rho = rhoP) when the solver
    // registers them, otherwise alpha.grains, alphaPhi0.grains and
    // rho = phib*rhoP
    alphaGiven_ = dict.readIfPresent("alpha", alphaName_);
    if (!alphaGiven_)
    {
        alphaName_ =
            mesh_.foundObject<volScalarField>("grainFraction")
          ? "grainFraction" : "alpha.grains";
    }
    alphaPhiGiven_ = dict.readIfPresent("alphaPhi", alphaPhiName_);
    if (!alphaPhiGiven_)
    {
        alphaPhiName_ =
            mesh_.foundObject<surfaceScalarField>("grainPhi0")
          ? "grainPhi0" : "alphaPhi0.grains";
    }
    dict.readIfPresent("phi", phiName_);

    solidFraction_ = (alphaName_ == "grainFraction");

    readDensity(dict);

    readStop(dict);

    steadyTolerance_ =
        checkedEntries::getOrDefault
        (
            dict, "steadyTolerance", dimless, 0.1, checkedEntries::positive()
        ).value();

    steadyAveraging_ =
        checkedEntries::getOrDefault
        (
            dict, "steadyAveraging", dimless, 0.05, checkedEntries::fraction()
        ).value();

    readAnalytical(dict);

    Info<< type() << " " << name() << ":" << nl
        << "    patches          "
        << flatOutput(wordList(mesh_.boundaryMesh().names(), patchIDs_))
        << nl
        << "    alpha            " << alphaName_ << nl
        << "    alphaPhi         " << alphaPhiName_ << nl
        << "    phi              " << phiName_ << nl
        << "    rho              " << rho_ << " kg/m3" << nl
        << "    scale            " << scale_ << nl
        << "    steadyTolerance  " << steadyTolerance_ << nl
        << "    steadyAveraging  " << steadyAveraging_ << nl;

    if (stopEnabled_)
    {
        Info<< "    steadyStop       tolerance " << stopTolerance_
            << ", minWindow " << stopMinWindow_ << " s"
            << (stopRestartWindow_ ? ", window from this run's start" : "")
            << " (end time " << time_.endTime().value() << " s at most)"
            << nl;
    }

    if (model_.valid())
    {
        const siloFlowModel::result r(model_->solve(Qair_));
        Info<< "    analytical       " << model_->silo()
            << ", Qair = " << Qair_ << " m3/s: Q = " << r.Q
            << " kg/s (Q0 = " << r.Q0 << " kg/s)" << nl;
    }

    Info<< endl;

    return true;
}


bool Foam::functionObjects::orificeMassFlow::execute()
{
    const auto* alphaPtr = mesh_.findObject<volScalarField>(alphaName_);

    if (!alphaPtr)
    {
        WarningInFunction
            << "Unable to find volume fraction field " << alphaName_
            << endl;

        return false;
    }

    const label timeIndex = time_.timeIndex();

    if (timeIndex == lastTimeIndex_)
    {
        return true;
    }
    if (timeIndex != lastTimeIndex_ + 1)
    {
        WarningInFunction
            << "Executed at time index " << timeIndex << " after "
            << lastTimeIndex_ << ": the discharged mass only counts the"
            << " executed steps (use executeControl timeStep, interval 1)"
            << endl;
    }

    const volScalarField& alpha = *alphaPtr;

    if
    (
        !alphaPhiGiven_ && alphaPhiName_ != "grainPhi0"
     && mesh_.foundObject<surfaceScalarField>("grainPhi0")
    )
    {
        // Registered after this function object was constructed
        alphaPhiName_ = "grainPhi0";
        Info<< type() << " " << name() << ": using " << alphaPhiName_
            << endl;
    }

    const auto* alphaPhiPtr =
        mesh_.findObject<surfaceScalarField>(alphaPhiName_);
    const auto* phiPtr = mesh_.findObject<surfaceScalarField>(phiName_);

    if (!alphaPhiPtr && !phiPtr)
    {
        WarningInFunction
            << "Unable to find the flux fields " << alphaPhiName_
            << " and " << phiName_ << endl;

        return false;
    }

    if (!alphaPhiPtr && !fallbackReported_)
    {
        Info<< type() << " " << name() << ": " << alphaPhiName_
            << " not registered; using " << alphaName_ << "*" << phiName_
            << " on the patches (the mass balance is then only approximate)"
            << endl;
        fallbackReported_ = true;
    }

    if (M0_ < 0)
    {
        // Mass from which the discrete alpha update of this step started
        M0_ = alpha.nOldTimes() ? mass(alpha.oldTime()) : remaining_;
    }

    // Mass flow rate out through each non-coupled patch [kg/s]
    const polyBoundaryMesh& pbm = mesh_.boundaryMesh();
    scalarField patchOut(pbm.size(), Zero);

    forAll(pbm, patchi)
    {
        if (pbm[patchi].coupled())
        {
            continue;
        }

        if (alphaPhiPtr)
        {
            patchOut[patchi] =
                scale_*rho_*sum(alphaPhiPtr->boundaryField()[patchi]);
        }
        else
        {
            patchOut[patchi] =
                scale_*rho_
               *sum
                (
                    alpha.boundaryField()[patchi]
                   *phiPtr->boundaryField()[patchi]
                );
        }
    }

    Pstream::listCombineGather(patchOut, plusEqOp<scalar>());
    Pstream::listCombineScatter(patchOut);

    const scalar QAll = sum(patchOut);

    Qi_ = 0;
    forAll(patchIDs_, i)
    {
        QiPatch_[i] = patchOut[patchIDs_[i]];
        Qi_ += QiPatch_[i];
    }
    otherQ_ = QAll - Qi_;

    const scalar deltaT = time_.deltaTValue();

    discharged_ += Qi_*deltaT;
    totalOut_ += QAll*deltaT;

    remaining_ = mass(alpha);
    balanceError_ = (remaining_ + totalOut_ - M0_)/max(M0_, VSMALL);

    lastTimeIndex_ = timeIndex;

    setProperty("fileStartTime", fileStartTime_);
    setProperty("M0", M0_);
    setProperty("discharged", discharged_);
    setProperty("totalOut", totalOut_);
    {
        std::ostringstream oss;
        oss.precision(17);
        oss << M0_ << ' ' << discharged_ << ' ' << totalOut_;
        setProperty("exactState", string(oss.str()));
    }

    setResult("Qi", Qi_);
    setResult("discharged", discharged_);
    setResult("remaining", remaining_);
    setResult("balanceError", balanceError_);
    setResult("otherOutflow", otherQ_);

    return true;
}


bool Foam::functionObjects::orificeMassFlow::write()
{
    if
    (
        lastTimeIndex_ != time_.timeIndex() || M0_ < 0
     || lastWriteIndex_ == time_.timeIndex()
    )
    {
        // Nothing computed for this time, or its row already written
        return true;
    }
    lastWriteIndex_ = time_.timeIndex();

    Ostream& os = file();

    // The time at the file's precision, as every other column (not
    // Time::timeName, whose precision depends on the run's history)
    const scalar tNow = time_.timeOutputValue();
    os  << setw(charWidth()) << tNow;

    os  << Qi_ << tab
        << discharged_ << tab
        << remaining_ << tab
        << balanceError_ << tab
        << otherQ_;

    if (patchIDs_.size() > 1)
    {
        for (const scalar q : QiPatch_)
        {
            os  << tab << q;
        }
    }

    os  << endl;

    // The history as it reads back from the file, so that a restarted
    // run sees the same numbers as an uninterrupted one
    tHist_.append(asWritten(tNow));
    QHist_.append(asWritten(Qi_));
    mHist_.append(asWritten(discharged_));

    Log << type() << " " << name() << " write:" << nl
        << "    Qi = " << Qi_ << " kg/s" << nl
        << "    discharged = " << discharged_ << " kg" << nl
        << "    remaining = " << remaining_ << " kg" << nl
        << "    balanceError = " << balanceError_ << nl
        << "    otherOutflow = " << otherQ_ << " kg/s" << nl
        << endl;

    checkStop();

    return true;
}


bool Foam::functionObjects::orificeMassFlow::end()
{
    reportSteady();

    return true;
}


// ************************************************************************* //
