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

#include "dischargeStats.H"
#include "ListOps.H"

// * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * * //

Foam::scalar Foam::dischargeStats::slope
(
    const UList<scalar>& x,
    const UList<scalar>& y,
    const label a,
    const label b
)
{
    const label n = b - a;
    if (n < 2)
    {
        return 0;
    }

    scalar xm = 0, ym = 0;
    for (label i = a; i < b; ++i)
    {
        xm += x[i];
        ym += y[i];
    }
    xm /= n;
    ym /= n;

    scalar sxy = 0, sxx = 0;
    for (label i = a; i < b; ++i)
    {
        sxy += (x[i] - xm)*(y[i] - ym);
        sxx += sqr(x[i] - xm);
    }

    return sxx > VSMALL ? sxy/sxx : 0;
}


void Foam::dischargeStats::meanStd
(
    const UList<scalar>& v,
    const label a,
    const label b,
    scalar& mean,
    scalar& stdDev
)
{
    scalar s = 0, s2 = 0;
    for (label i = a; i < b; ++i)
    {
        s += v[i];
        s2 += sqr(v[i]);
    }
    const label n = b - a;
    mean = s/n;
    stdDev = Foam::sqrt(Foam::max(s2/n - Foam::sqr(mean), scalar(0)));
}


Foam::scalar Foam::dischargeStats::median(scalarList v)
{
    if (v.empty())
    {
        return 0;
    }

    Foam::sort(v);
    const label n = v.size();

    return (n % 2) ? v[n/2] : 0.5*(v[n/2 - 1] + v[n/2]);
}


// ************************************************************************* //
