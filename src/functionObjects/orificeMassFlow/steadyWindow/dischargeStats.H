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

Namespace
    Foam::dischargeStats

Description
    Statistics of the discharge history over a range of rows [a, b): the
    least-squares slope (of the discharged mass against time: the flow
    rate), the mean and standard deviation, and the median.

SourceFiles
    dischargeStats.C

\*---------------------------------------------------------------------------*/

#ifndef dischargeStats_H
#define dischargeStats_H

#include "scalarList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace dischargeStats
{

//- Least-squares slope of y against x over [a, b); 0 with fewer than two
//  rows or all x equal
scalar slope
(
    const UList<scalar>& x,
    const UList<scalar>& y,
    const label a,
    const label b
);

//- Mean and standard deviation (population) of v over [a, b)
void meanStd
(
    const UList<scalar>& v,
    const label a,
    const label b,
    scalar& mean,
    scalar& stdDev
);

//- Median of v; 0 if empty
scalar median(scalarList v);

} // End namespace dischargeStats
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
