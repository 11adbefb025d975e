// Helpers the telemetry subcommands share: the scenario's epoch and the synthesiser's options
// (reading a telemetry file of any kind: core/telemetry/telemetry_file.hpp).
#pragma once

#include <optional>
#include <string>

#include "app/cli/command.hpp"
#include "core/mission/mission.hpp"
#include "core/telemetry/synthesizer.hpp"
#include "core/telemetry/telemetry.hpp"

namespace vizir::cli {

JulianDate2 missionEpochUtc(const Mission& mission);

/// The synthesiser's options (t0/t1 left at 0): --period-s, --noise-position-m,
/// --noise-velocity-m-s, --noise-attitude-arcsec, --gaps FROM:TO,..., --seed, --sign-flips.
SynthOptions synthOptionsFromArgs(const Args& args);
/// The value options synthOptionsFromArgs reads (the flag is "sign-flips").
std::set<std::string> synthValueOptions();

}  // namespace vizir::cli
