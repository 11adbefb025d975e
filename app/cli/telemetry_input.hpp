// Helpers the telemetry subcommands share: the scenario's epoch, and reading a telemetry file
// of any supported kind (CSV, CCSDS OEM, CCSDS AEM; told apart by their first line).
#pragma once

#include <optional>
#include <string>

#include "app/cli/command.hpp"
#include "core/mission/mission.hpp"
#include "core/telemetry/synthesizer.hpp"
#include "core/telemetry/telemetry.hpp"

namespace vizir::cli {

JulianDate2 missionEpochUtc(const Mission& mission);
Telemetry readAnyTelemetry(const std::string& path, const std::optional<JulianDate2>& epoch_utc);

/// The synthesiser's options (t0/t1 left at 0): --period-s, --noise-position-m,
/// --noise-velocity-m-s, --noise-attitude-arcsec, --gaps FROM:TO,..., --seed, --sign-flips.
SynthOptions synthOptionsFromArgs(const Args& args);
/// The value options synthOptionsFromArgs reads (the flag is "sign-flips").
std::set<std::string> synthValueOptions();

}  // namespace vizir::cli
