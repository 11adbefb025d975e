// Reading a telemetry file of any supported kind (interfaces.md "Telemetry files": CSV, CCSDS
// OEM, CCSDS AEM, KVN or NDM/XML), told apart by the first non-blank line (or the XML root).
// Shared by the CLI and the GUI.
#pragma once

#include <optional>
#include <string>

#include "core/telemetry/telemetry.hpp"

namespace vizir {

/// "OEM", "AEM" (KVN or XML), "XML" (another document) or "CSV" for a file's text.
std::string telemetryKind(const std::string& text);

/// Throws InputError naming the file (and line) on unreadable or malformed input.
Telemetry readTelemetryFile(const std::string& path, const std::optional<JulianDate2>& epoch_utc);

}  // namespace vizir
