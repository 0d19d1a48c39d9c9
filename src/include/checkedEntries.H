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

InNamespace
    Foam::checkedEntries

Description
    Read dimensioned scalar coefficients from a dictionary with their
    expected dimensions and a valid range; anything outside the range stops
    with a FatalIOError naming the file, the keyword, the value and the range.

    Header-only; shared by the project's libraries.

\*---------------------------------------------------------------------------*/

#ifndef checkedEntries_H
#define checkedEntries_H

#include "dictionary.H"
#include "dimensionedScalar.H"
#include "IOstreams.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace checkedEntries
{

//- Bounds of a valid range; open or closed at each end
struct range
{
    scalar lo;
    scalar hi;
    bool openLo;
    bool openHi;

    bool ok(const scalar v) const
    {
        return
            (openLo ? v > lo : v >= lo)
         && (openHi ? v < hi : v <= hi);
    }

    void write(Ostream& os) const
    {
        os  << (openLo ? "(" : "[") << lo << ", ";
        if (hi >= GREAT) { os << "inf"; } else { os << hi; }
        os  << (openHi ? ")" : "]");
    }
};

//- (0, inf)
inline range positive() { return {0, GREAT, true, true}; }

//- [0, inf)
inline range nonNegative() { return {0, GREAT, false, true}; }

//- (0, 1)
inline range fraction() { return {0, 1, true, true}; }

//- Stop if the value is outside the range
inline void check
(
    const dictionary& dict,
    const word& key,
    const scalar v,
    const range& r
)
{
    if (!r.ok(v))
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' = " << v << " in dictionary "
            << dict.name() << " is out of range: valid range is ";
        r.write(FatalIOError);
        FatalIOError << exit(FatalIOError);
    }
}

//- Mandatory dimensioned entry with dimension and range check
inline dimensionedScalar get
(
    const dictionary& dict,
    const word& key,
    const dimensionSet& dims,
    const range& r
)
{
    if (!dict.found(key))
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' not found in dictionary "
            << dict.name() << " (expected dimensions " << dims
            << ", valid range ";
        r.write(FatalIOError);
        FatalIOError << ")" << exit(FatalIOError);
    }
    dimensionedScalar ds(key, dims, dict);
    check(dict, key, ds.value(), r);
    return ds;
}

//- Optional dimensioned entry with default, dimension and range check
inline dimensionedScalar getOrDefault
(
    const dictionary& dict,
    const word& key,
    const dimensionSet& dims,
    const scalar deflt,
    const range& r
)
{
    if (!dict.found(key))
    {
        return dimensionedScalar(key, dims, deflt);
    }
    return get(dict, key, dims, r);
}

} // End namespace checkedEntries
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
