// Reading a telemetry file of any supported kind (doc/formats.md §5: CSV, CCSDS
// OEM, CCSDS AEM, KVN or NDM/XML), told apart by the first non-blank line (or the XML root).
// Shared by the CLI and the GUI.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/telemetry/telemetry.hpp"

namespace vizir {

/// "OEM", "AEM" (KVN or XML), "XML" (another document) or "CSV" for a file's text.
std::string telemetryKind(const std::string& text);

/// Throws InputError naming the file (and line) on unreadable or malformed input.
Telemetry readTelemetryFile(const std::string& path, const std::optional<JulianDate2>& epoch_utc);

/// A kind of file readTelemetryFile reads, for file dialogs: a name and the usual file-name
/// patterns (the dispatch itself goes by content, so a file named otherwise reads the same).
struct TelemetryFileFormat {
  std::string name;
  std::vector<std::string> patterns;  ///< e.g. "*.oem"
};
/// Every kind above, in the order a dialog lists them: add a reader's kind here too.
const std::vector<TelemetryFileFormat>& telemetryFileFormats();

}  // namespace vizir
