#include "core/telemetry/telemetry_file.hpp"

#include <fstream>

#include "core/io/run_files.hpp"
#include "core/telemetry/aem.hpp"
#include "core/telemetry/oem.hpp"
#include "core/telemetry/telemetry_csv.hpp"
#include "core/util/errors.hpp"

namespace vizir {

Telemetry readTelemetryFile(const std::string& path, const std::optional<JulianDate2>& epoch_utc) {
  checkInputFile(path);  // a directory is said to be one
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot read the file");
  std::string first;
  while (std::getline(in, first) && first.find_first_not_of(" \t\r") == std::string::npos) {
  }
  CcsdsReadOptions o;
  o.epoch_utc = epoch_utc;
  if (first.find("CCSDS_OEM_VERS") != std::string::npos) return readOem(path, o);
  if (first.find("CCSDS_AEM_VERS") != std::string::npos) return readAem(path, o);
  return readTelemetryCsv(path, epoch_utc);
}

}  // namespace vizir
