#include "core/telemetry/telemetry_file.hpp"

#include <fstream>

#include "core/io/run_files.hpp"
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

namespace {

/// The first bytes of a file: enough to tell XML, a CCSDS KVN header or a CSV apart, without
/// holding a day of CSV telemetry in memory twice (the CSV reader streams).
std::string fileHead(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot read the file");
  std::string head(64 * 1024, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<size_t>(in.gcount()));
  return head;
}

}  // namespace

Telemetry readTelemetryFile(const std::string& path, const std::optional<JulianDate2>& epoch_utc) {
  checkInputFile(path);  // a directory is said to be one
  const std::string head = fileHead(path);
  CcsdsReadOptions o;
  o.epoch_utc = epoch_utc;
  const bool xml = looksLikeXml(head);
  const std::string head_kind = xml ? "XML" : telemetryKind(head);
  if (head_kind == "CSV") return readTelemetryCsv(path, epoch_utc);
  const std::string text = readTextFile(path);
  const std::string kind = telemetryKind(text);
  if (kind == "OEM" || kind == "AEM") {
    const CcsdsMessage m = ccsdsMessage(path, text, kind);
    return kind == "OEM" ? oemTelemetry(m, o) : aemTelemetry(m, o);
  }
  throw InputError(path + ": an XML document that is not a CCSDS OEM or AEM (root <oem> or <aem> expected)");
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
