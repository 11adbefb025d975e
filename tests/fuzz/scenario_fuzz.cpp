// Fuzz target of the scenario parser (libFuzzer entry point; also driven by replay_main.cpp in
// the ordinary build). Any input may be rejected, but only with a ScenarioError, and an
// accepted input must round-trip: missionToJson is a fixed point of parse, and the Mission
// passes validateMission. Anything else aborts, which the fuzzer reports as a crash.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/mission/mission_json.hpp"

namespace {
[[noreturn]] void fail(const char* what, const std::string& detail) {
  std::fprintf(stderr, "scenario_fuzz: %s\n%s\n", what, detail.c_str());
  std::abort();
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  vizir::Mission m;
  try {
    m = vizir::parseMission(text, "fuzz.json");
  } catch (const vizir::ScenarioError& e) {
    if (e.messages().empty()) fail("ScenarioError without a message", text);
    return 0;  // rejected with messages: fine
  }
  const auto problems = vizir::validateMission(m, "fuzz.json");
  if (!problems.empty()) fail("accepted mission fails validateMission", problems.front());
  const std::string once = vizir::missionToJson(m);
  std::string twice;
  try {
    twice = vizir::missionToJson(vizir::parseMission(once, "roundtrip.json"));
  } catch (const vizir::ScenarioError& e) {
    fail("canonical text of an accepted mission is rejected", std::string(e.what()) + "\n" + once);
  }
  if (twice != once) fail("round trip changed the canonical text", once + "\n---\n" + twice);
  return 0;
}
