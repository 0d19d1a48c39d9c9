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

Class
    Foam::functionObjects::dischargeRecord

Description
    The time series of orificeMassFlow,
    postProcessing/\<name\>/\<first start time\>/orificeMassFlow.dat: one
    row a write (Time, Qi [kg/s], discharged [kg], remaining [kg],
    balanceError [-], otherOutflow [kg/s], and with several patches one
    Q_\<patch\> [kg/s] column each), all columns at writePrecision.

    It keeps the written rows as they read back from the file (the
    dischargeHistory the steady-window detectors read), so that a
    restarted run sees the same numbers as an uninterrupted one.

    Restart continuation: a restarted run goes on writing into the file of
    the first run: rows later than the restart time are dropped, a comment
    line marks the restart, and new rows are appended, so that one
    continuous record results; the history is reloaded from the kept rows.

SourceFiles
    dischargeRecord.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_dischargeRecord_H
#define functionObjects_dischargeRecord_H

#include "writeFile.H"
#include "dischargeHistory.H"
#include "wordList.H"
#include "scalarList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                       Class dischargeRecord Declaration
\*---------------------------------------------------------------------------*/

class dischargeRecord
:
    public writeFile
{
    // Private Data

        // Header values

            wordList patchNames_;
            scalar rho_;
            scalar scale_;
            word alphaName_;
            word alphaPhiName_;

        //- Start time of the file being written (first run's start time)
        scalar fileStartTime_;

        //- The written rows as they read back from the file
        dischargeHistory history_;


    // Private Member Functions

        //- Output file header information
        void writeFileHeader(Ostream& os);

        //- No copy construct
        dischargeRecord(const dischargeRecord&) = delete;

        //- No copy assignment
        void operator=(const dischargeRecord&) = delete;


public:

    // Constructors

        //- Construct for the function object name; the file is
        //  fileName.dat
        dischargeRecord
        (
            const objectRegistry& obr,
            const word& name,
            const word& fileName
        );


    //- Destructor
    virtual ~dischargeRecord() = default;


    // Member Functions

        //- Set the values written in the header
        void setHeader
        (
            const wordList& patchNames,
            const scalar rho,
            const scalar scale,
            const word& alphaName,
            const word& alphaPhiName
        );

        //- Open the file of the run that started at fileStartTime; if
        //  restarted, continue that file (and reload the history)
        void open(const bool restarted, const scalar fileStartTime);

        //- Start time of the file (the first run's)
        scalar fileStartTime() const
        {
            return fileStartTime_;
        }

        //- Directory of the file (postProcessing/name/first start time)
        fileName dir() const;

        //- Digits written
        label precision() const
        {
            return writePrecision_;
        }

        //- Value as it reads back from the file (writePrecision digits)
        scalar asWritten(const scalar v) const;

        //- Write a row at the current time and append it to the history
        void writeRow
        (
            const scalar Qi,
            const scalar discharged,
            const scalar remaining,
            const scalar balanceError,
            const scalar otherOutflow,
            const UList<scalar>& QiPatch
        );

        //- The written rows
        const dischargeHistory& history() const
        {
            return history_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
