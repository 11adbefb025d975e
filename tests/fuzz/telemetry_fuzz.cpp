// Fuzz target of the telemetry readers (libFuzzer entry point; also driven by replay_main.cpp in
// the ordinary build, ctest telemetry_fuzz_smoke): every input goes through the CCSDS KVN
// structure as an OEM and as an AEM, the NDM/XML reader when it looks like XML, each followed by
// its interpreter, and the telemetry CSV reader. Each may read the input or refuse it, but only
// with an InputError whose message names the file; a read result must hold samples, and a CCSDS
// one at finite times (epochs are parsed; the CSV reader passes "nan"/"inf" on to the replay's
// checks, telemetry_csv.hpp). Anything else (another exception, a crash, a hang) fails the run.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <unistd.h>

#include "core/telemetry/aem.hpp"
#include "core/telemetry/ccsds_xml.hpp"
#include "core/telemetry/oem.hpp"
#include "core/telemetry/telemetry_csv.hpp"
#include "core/util/errors.hpp"

namespace {

[[noreturn]] void fail(const char* what, const std::string& detail, const std::string& input) {
  std::fprintf(stderr, "telemetry_fuzz: %s\n%s\n--- input ---\n%s\n", what, detail.c_str(), input.c_str());
  std::abort();
}

template <class F>
void expectReadOrRefused(const char* reader, const std::string& path, const std::string& input, F&& f,
                         bool finite_times = true) {
  try {
    const vizir::Telemetry tm = f();
    if (tm.samples.empty()) fail(reader, "read, but no sample", input);
    for (const vizir::TelemetrySample& s : tm.samples)
      if (finite_times && !std::isfinite(s.t_s)) fail(reader, "read, but a sample time is not finite", input);
  } catch (const vizir::InputError& e) {
    if (std::string(e.what()).find(path) == std::string::npos) fail(reader, std::string("message without the file: ") + e.what(), input);
  } catch (const std::exception& e) {
    fail(reader, std::string("not an InputError: ") + e.what(), input);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::string path = "fuzz.txt";
  vizir::CcsdsReadOptions any;
  any.allow_any_center = true;  // reach past the centre to the rest of the checks
  expectReadOrRefused("OEM", path, text, [&] { return vizir::oemTelemetry(vizir::kvnMessage(path, text, "OEM"), any); });
  expectReadOrRefused("AEM", path, text, [&] { return vizir::aemTelemetry(vizir::kvnMessage(path, text, "AEM"), any); });
  if (vizir::looksLikeXml(text)) {
    expectReadOrRefused("XML OEM", path, text, [&] { return vizir::oemTelemetry(vizir::xmlMessage(path, text, "OEM"), any); });
    expectReadOrRefused("XML AEM", path, text, [&] { return vizir::aemTelemetry(vizir::xmlMessage(path, text, "AEM"), any); });
  }
  // The CSV reader reads a file: one per process, rewritten for each input.
  static const std::string csv = "/tmp/vizir_telemetry_fuzz_" + std::to_string(getpid()) + ".csv";
  std::ofstream(csv, std::ios::binary | std::ios::trunc) << text;
  expectReadOrRefused("CSV", csv, text, [&] { return vizir::readTelemetryCsv(csv); }, false);
  return 0;
}
