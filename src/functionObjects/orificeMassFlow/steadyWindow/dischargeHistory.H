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
    Foam::dischargeHistory

Description
    The written rows of the orifice record that the steady-window detectors
    read: time [s], granular mass flow rate Q_i [kg/s] and discharged mass
    [kg], each as it reads back from the record file.

SourceFiles
    (header only)

\*---------------------------------------------------------------------------*/

#ifndef dischargeHistory_H
#define dischargeHistory_H

#include "DynamicList.H"
#include "scalar.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class dischargeHistory Declaration
\*---------------------------------------------------------------------------*/

struct dischargeHistory
{
    //- Time of each row [s]
    DynamicList<scalar> t;

    //- Granular mass flow rate out through the orifice [kg/s]
    DynamicList<scalar> Q;

    //- Cumulative discharged mass [kg]
    DynamicList<scalar> m;

    //- Number of rows
    label size() const
    {
        return t.size();
    }

    //- Append a row
    void append(const scalar ti, const scalar Qi, const scalar mi)
    {
        t.append(ti);
        Q.append(Qi);
        m.append(mi);
    }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
