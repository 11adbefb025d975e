// Helpers the telemetry subcommands share: the scenario's epoch, and reading a telemetry file
// of any supported kind (CSV, CCSDS OEM, CCSDS AEM; told apart by their first line).
#pragma once

#include <optional>
#include <string>

#include "core/mission/mission.hpp"
#include "core/telemetry/telemetry.hpp"

namespace vizir::cli {

JulianDate2 missionEpochUtc(const Mission& mission);
Telemetry readAnyTelemetry(const std::string& path, const std::optional<JulianDate2>& epoch_utc);

}  // namespace vizir::cli
