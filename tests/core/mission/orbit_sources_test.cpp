// The orbit kinds that read their orbit from elsewhere: "tle" (two lines, checked by
// the TLE reader with the pointer and the column) and "ephemeris" (a file, relative to the
// scenario's folder): parsing, validation messages, writing back, and saving elsewhere.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "core/mission/mission_json.hpp"
#include "tests/core/mission/mission_test_util.hpp"

namespace vizir {
namespace {

namespace fs = std::filesystem;
using test::baseScenario;
using test::errorsOf;

const char* kL1 = "1 40697U 15028A   26240.35000000  .00000072  00000+0  43619-4 0  9999";
const char* kL2 = "2 40697  98.5680 315.2247 0001012  94.1420 265.9880 14.30818200577455";

nlohmann::ordered_json tleScenario(const std::string& l1 = kL1, const std::string& l2 = kL2) {
  auto j = baseScenario();
  j["orbit"] = {{"kind", "tle"}, {"tle_line1", l1}, {"tle_line2", l2}};
  return j;
}

TEST(OrbitSources, TleReadsAndWritesBack) {
  const Mission m = parseMission(tleScenario().dump(), "m.json");
  EXPECT_EQ(m.orbit.kind, OrbitKind::Tle);
  EXPECT_EQ(m.orbit.tle_line1, kL1);
  EXPECT_EQ(m.orbit.tle_line2, kL2);
  const std::string text = missionToJson(m);
  EXPECT_EQ(missionToJson(parseMission(text, "again.json")), text);
  EXPECT_EQ(text.find("perturbations"), std::string::npos);  // SGP4 has its own
}

TEST(OrbitSources, TleProblemsNamePointerAndColumn) {
  std::string bad = kL1;
  bad[68] = '3';
  EXPECT_EQ(errorsOf(tleScenario(bad).dump()),
            std::vector<std::string>{"m.json: /orbit/tle_line1: column 69: checksum 3 does not match the "
                                     "line's (columns 1-68 sum to 9 mod 10)"});
  std::string short2 = std::string(kL2).substr(0, 60);
  const auto e = errorsOf(tleScenario(kL1, short2).dump());
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0], "m.json: /orbit/tle_line2: column 61: the line has 60 characters, a TLE line has 69");
  auto j = tleScenario();
  j["orbit"]["perturbations"] = {"j2"};
  j["orbit"]["altitude_km"] = 600;
  EXPECT_EQ(errorsOf(j.dump()), (std::vector<std::string>{"m.json: /orbit/perturbations: not a key of a tle orbit",
                                                          "m.json: /orbit/altitude_km: not a key of a tle orbit"}));
  j = tleScenario();
  j["orbit"].erase("tle_line2");
  EXPECT_EQ(errorsOf(j.dump()).at(0), "m.json: /orbit/tle_line2: required key \"tle_line2\" is missing");
}

TEST(OrbitSources, EphemerisFileIsRelativeToTheScenario) {
  const fs::path dir = fs::temp_directory_path() / ("vizir_orbit_sources_" + std::to_string(::getpid()));
  fs::create_directories(dir / "sub");
  std::ofstream(dir / "sub" / "orbit.oem") << "CCSDS_OEM_VERS = 2.0\n";
  auto j = baseScenario();
  j["orbit"] = {{"kind", "ephemeris"}, {"file", "sub/orbit.oem"}};
  std::ofstream(dir / "m.json") << j.dump(2);
  const Mission m = loadMission((dir / "m.json").string());
  EXPECT_EQ(m.orbit.ephemeris_file, "sub/orbit.oem");
  EXPECT_EQ(fs::path(ephemerisPath(m.orbit)), dir / "sub" / "orbit.oem");
  // Saved into another folder, the file name follows (the same file).
  fs::create_directories(dir / "elsewhere");
  saveMission(m, (dir / "elsewhere" / "copy.json").string());
  const Mission copy = loadMission((dir / "elsewhere" / "copy.json").string());
  EXPECT_EQ(copy.orbit.ephemeris_file, "../sub/orbit.oem");
  EXPECT_EQ(fs::path(ephemerisPath(copy.orbit)).lexically_normal(), dir / "sub" / "orbit.oem");
  // A missing file is named with the pointer (from the scenario's folder).
  j["orbit"]["file"] = "sub/none.oem";
  std::ofstream(dir / "m2.json") << j.dump(2);
  try {
    loadMission((dir / "m2.json").string());
    ADD_FAILURE() << "accepted";
  } catch (const ScenarioError& e) {
    ASSERT_EQ(e.messages().size(), 1u);
    EXPECT_NE(e.messages()[0].find("m2.json: /orbit/file: the ephemeris file " + (dir / "sub" / "none.oem").string() +
                                   ": cannot read the file"),
              std::string::npos)
        << e.messages()[0];
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace vizir
