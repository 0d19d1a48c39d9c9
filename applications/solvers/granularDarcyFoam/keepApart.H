// A time directory set aside under a free name <dir>.<tag> (or
// <dir>.<tag>.N), kept for inspection: an incomplete one (checkRestart.H,
// tag "incomplete") or the state the stability guard stopped at
// (stabilityGuard.H, tag "unstable").  Returns the new name; a failed
// rename is fatal.
namespace Foam
{
inline fileName keepApart(const fileName& dir, const word& tag)
{
    fileName kept(dir + "." + tag);
    for (label n = 1; exists(kept, false); ++n)
    {
        kept = dir + "." + tag + "." + Foam::name(n);
    }
    if (!mv(dir, kept))
    {
        FatalErrorInFunction
            << "Cannot rename the time directory " << dir << " to " << kept
            << exit(FatalError);
    }
    return kept;
}
}
