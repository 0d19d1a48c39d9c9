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

#include "dischargeRecord.H"
#include "Time.H"
#include "IFstream.H"
#include "OFstream.H"
#include "Pstream.H"

#include <cstdlib>
#include <sstream>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::dischargeRecord::dischargeRecord
(
    const objectRegistry& obr,
    const word& name,
    const word& fileName
)
:
    writeFile(obr, name, fileName, false),
    patchNames_(),
    rho_(0),
    scale_(1),
    alphaName_(),
    alphaPhiName_(),
    fileStartTime_(obr.time().value()),
    history_()
{
    writeToFile_ = true;
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::functionObjects::dischargeRecord::writeFileHeader(Ostream& os)
{
    writeHeader(os, "Granular mass flow out through patches");
    writeHeaderValue(os, "Patches", flatOutput(patchNames_));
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

    if (patchNames_.size() > 1)
    {
        for (const word& patchName : patchNames_)
        {
            writeTabbed(os, "Q_" + patchName + "[kg/s]");
        }
    }

    os  << endl;

    writtenHeader_ = true;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::functionObjects::dischargeRecord::setHeader
(
    const wordList& patchNames,
    const scalar rho,
    const scalar scale,
    const word& alphaName,
    const word& alphaPhiName
)
{
    patchNames_ = patchNames;
    rho_ = rho;
    scale_ = scale;
    alphaName_ = alphaName;
    alphaPhiName_ = alphaPhiName;
}


Foam::fileName Foam::functionObjects::dischargeRecord::dir() const
{
    const Time& time = fileObr_.time();

    const scalar tFile =
        useUserTime_ ? time.timeToUserTime(fileStartTime_) : fileStartTime_;

    return baseFileDir()/prefix_/Time::timeName(tFile);
}


void Foam::functionObjects::dischargeRecord::open
(
    const bool restarted,
    const scalar fileStartTime
)
{
    const Time& time = fileObr_.time();
    const scalar tNow = time.value();

    fileStartTime_ = fileStartTime;
    startTime_ = fileStartTime_;

    // Rows kept from the first run's file (master only)
    DynamicList<string> headerLines;
    DynamicList<string> rows;

    scalarList t, Q, m;

    if (Pstream::master() && writeToFile_)
    {
        const fileName fDir(dir());
        const fileName fName(fDir/(fileName_ + ".dat"));

        mkDir(fDir);

        if (restarted && isFile(fName))
        {
            // Rows more than a fraction of a time step later than the
            // restart time are dropped
            const scalar tMax =
                (useUserTime_ ? time.timeOutputValue() : tNow)
              + 0.1*time.timeToUserTime(time.deltaTValue());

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

            Info<< fileName_ << " " << prefix_ << ": restart at time "
                << time.timeName() << ", continuing " << fName
                << " (" << rows.size() << " rows kept)" << endl;
        }
        else if (restarted)
        {
            WarningInFunction
                << "Restart from time " << time.timeName()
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
            os  << "# Restart at time = " << time.timeName() << endl;
            writtenHeader_ = true;
        }
    }

    Pstream::scatter(t);
    Pstream::scatter(Q);
    Pstream::scatter(m);

    history_.t = t;
    history_.Q = Q;
    history_.m = m;
}


Foam::scalar Foam::functionObjects::dischargeRecord::asWritten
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


void Foam::functionObjects::dischargeRecord::writeRow
(
    const scalar Qi,
    const scalar discharged,
    const scalar remaining,
    const scalar balanceError,
    const scalar otherOutflow,
    const UList<scalar>& QiPatch
)
{
    Ostream& os = file();

    // The time at the file's precision, as every other column (not
    // Time::timeName, whose precision depends on the run's history)
    const scalar tNow = fileObr_.time().timeOutputValue();
    os  << setw(charWidth()) << tNow;

    os  << Qi << tab
        << discharged << tab
        << remaining << tab
        << balanceError << tab
        << otherOutflow;

    if (QiPatch.size() > 1)
    {
        for (const scalar q : QiPatch)
        {
            os  << tab << q;
        }
    }

    os  << endl;

    // The history as it reads back from the file, so that a restarted
    // run sees the same numbers as an uninterrupted one
    history_.append(asWritten(tNow), asWritten(Qi), asWritten(discharged));
}


// ************************************************************************* //
