#include "core/telemetry/telemetry_file.hpp"

#include "core/telemetry/aem.hpp"
#include "core/telemetry/ccsds_xml.hpp"
#include "core/telemetry/oem.hpp"
#include "core/telemetry/telemetry_csv.hpp"
#include "core/util/errors.hpp"

namespace vizir {

std::string telemetryKind(const std::string& text) {
  if (looksLikeXml(text)) return xmlMessageKind(text).empty() ? "XML" : xmlMessageKind(text);
  const auto b = text.find_first_not_of(" \t\r\n");
  const std::string first = b == std::string::npos ? std::string() : text.substr(b, text.find('\n', b) - b);
  if (first.find("CCSDS_OEM_VERS") != std::string::npos) return "OEM";
  if (first.find("CCSDS_AEM_VERS") != std::string::npos) return "AEM";
  return "CSV";
}

Telemetry readTelemetryFile(const std::string& path, const std::optional<JulianDate2>& epoch_utc) {
  const std::string text = readTextFile(path);
  CcsdsReadOptions o;
  o.epoch_utc = epoch_utc;
  const std::string kind = telemetryKind(text);
  if (kind == "OEM" || kind == "AEM") {
    const CcsdsMessage m = ccsdsMessage(path, text, kind);
    return kind == "OEM" ? oemTelemetry(m, o) : aemTelemetry(m, o);
  }
  if (kind == "XML")
    throw InputError(path + ": an XML document that is not a CCSDS OEM or AEM (root <oem> or <aem> expected)");
  return readTelemetryCsv(path, epoch_utc);
}

const std::vector<TelemetryFileFormat>& telemetryFileFormats() {
  static const std::vector<TelemetryFileFormat> formats = {
      {"Telemetry CSV", {"*.csv"}},
      {"CCSDS OEM (KVN)", {"*.oem", "*.txt", "*.kvn"}},
      {"CCSDS AEM (KVN)", {"*.aem", "*.txt", "*.kvn"}},
  };
  return formats;
}

}  // namespace vizir
