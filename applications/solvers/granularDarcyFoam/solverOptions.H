// ---------------------------------------------------------------------------
// The solver's word options, as OpenFOAM Enums (read with
// checkedEntries::getEnum/getEnumOrDefault: a bad value stops with the file,
// the keyword, the value and the valid choices)
// ---------------------------------------------------------------------------

namespace Foam
{

//- constant/gasProperties gasModel: dry grains, Darcy, Darcy-Forchheimer
enum class gasModelType { none, Darcy, Forchheimer };

static const Enum<gasModelType> gasModelNames
({
    { gasModelType::none, "none" },
    { gasModelType::Darcy, "Darcy" },
    { gasModelType::Forchheimer, "Forchheimer" },
});

//- system/fvSolution PIMPLE pressureCoupling
enum class pressureCouplingType { projection, PISO };

static const Enum<pressureCouplingType> pressureCouplingNames
({
    { pressureCouplingType::projection, "projection" },
    { pressureCouplingType::PISO, "PISO" },
});

//- system/controlDict startFrom (Time reads it as a word; checkRestart.H
//  needs it before Time exists)
enum class startFromType { startTime, firstTime, latestTime };

static const Enum<startFromType> startFromNames
({
    { startFromType::startTime, "startTime" },
    { startFromType::firstTime, "firstTime" },
    { startFromType::latestTime, "latestTime" },
});

} // End namespace Foam
