// Reading a telemetry file of any supported kind (interfaces.md "Telemetry files": CSV, CCSDS
// OEM, CCSDS AEM), told apart by the first non-blank line. Shared by the CLI and the GUI.
#pragma once

#include <optional>
#include <string>

#include "core/telemetry/telemetry.hpp"

namespace vizir {

/// Throws InputError naming the file (and line) on unreadable or malformed input.
Telemetry readTelemetryFile(const std::string& path, const std::optional<JulianDate2>& epoch_utc);

}  // namespace vizir
