// Scenario problems as data (core/util/diagnostic.hpp): one case per code, each asserting the
// code, the pointer and the keyword a program reads, and that the printed line is made of them.
#include <functional>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/mission/mission_json.hpp"
#include "tests/core/mission/mission_test_util.hpp"

namespace vizir {
namespace {

using nlohmann::ordered_json;

struct CodeCase {
  const char* name;
  std::function<void(ordered_json&)> edit;
  const char* pointer;
  const char* keyword;
  DiagnosticCode code;
};

std::ostream& operator<<(std::ostream& os, const CodeCase& c) { return os << c.name; }

class ScenarioCode : public ::testing::TestWithParam<CodeCase> {};

TEST_P(ScenarioCode, CarriesCodePointerAndKeyword) {
  const CodeCase& c = GetParam();
  ordered_json j = test::baseScenario();
  c.edit(j);
  const std::vector<Diagnostic> problems = test::diagnosticsOf(j.dump());
  ASSERT_EQ(problems.size(), 1u) << c.name;
  const Diagnostic& d = problems[0];
  EXPECT_STREQ(diagnosticId(d.code), diagnosticId(c.code));
  EXPECT_EQ(d.file, "m.json");
  EXPECT_EQ(d.pointer, c.pointer);
  EXPECT_EQ(d.keyword, c.keyword);
  EXPECT_FALSE(d.whole_file);
  EXPECT_EQ(d.message(), "m.json: " + std::string(c.pointer) + ": " + d.text);
}

const CodeCase kCodes[] = {
    {"wrong_type", [](auto& j) { j["format"] = 1; }, "/format", "format", DiagnosticCode::WrongType},
    {"missing_key", [](auto& j) { j.erase("epoch_utc"); }, "/epoch_utc", "epoch_utc", DiagnosticCode::MissingKey},
    {"unknown_key", [](auto& j) { j["routs"] = ordered_json::array(); }, "/routs", "routs", DiagnosticCode::UnknownKey},
    {"foreign_key", [](auto& j) { j["orbit"]["a_km"] = 7000.0; }, "/orbit/a_km", "a_km", DiagnosticCode::ForeignKey},
    {"unknown_name", [](auto& j) { j["ellipsoid"] = "grs80"; }, "/ellipsoid", "ellipsoid", DiagnosticCode::UnknownName},
    {"not_positive", [](auto& j) { j["camera"]["focal_length_m"] = 0; }, "/camera/focal_length_m", "focal_length_m",
     DiagnosticCode::NotPositive},
    {"out_of_range", [](auto& j) { j["routes"][0]["start_roll_deg"] = 91.0; }, "/routes/0/start_roll_deg",
     "start_roll_deg", DiagnosticCode::OutOfRange},
    {"out_of_range_in_array", [](auto& j) { j["routes"][1]["points_deg"][0][0] = 91.0; }, "/routes/1/points_deg/0",
     "points_deg", DiagnosticCode::OutOfRange},
    {"rule", [](auto& j) { j["format"] = "vizir-scenario/2"; }, "/format", "format", DiagnosticCode::Rule},
};

INSTANTIATE_TEST_SUITE_P(Codes, ScenarioCode, ::testing::ValuesIn(kCodes),
                         [](const auto& param_info) { return std::string(param_info.param.name); });

TEST(ScenarioCode, DuplicateKeyAndWholeFileProblems) {
  std::string text = test::baseScenario().dump();
  text.replace(text.find("\"format\""), 0, "\"ellipsoid\": \"wgs84\", ");
  const std::vector<Diagnostic> dup = test::diagnosticsOf(text);
  ASSERT_EQ(dup.size(), 1u);
  EXPECT_EQ(dup[0].code, DiagnosticCode::DuplicateKey);
  EXPECT_EQ(dup[0].pointer, "/ellipsoid");

  const std::vector<Diagnostic> empty = test::diagnosticsOf(" \n");
  ASSERT_EQ(empty.size(), 1u);
  EXPECT_EQ(empty[0].code, DiagnosticCode::File);
  EXPECT_TRUE(empty[0].whole_file);
  EXPECT_EQ(empty[0].message(), "m.json: the file is empty");

  const std::vector<Diagnostic> syntax = test::diagnosticsOf("{\n  \"format\": \"vizir-scenario/1\",\n  \"orbit\": {,}\n}");
  ASSERT_EQ(syntax.size(), 1u);
  EXPECT_EQ(syntax[0].code, DiagnosticCode::Syntax);
  EXPECT_TRUE(syntax[0].pointer.empty());
}

TEST(ScenarioCode, NotFiniteFromAValidatedMission) {
  Mission m = parseMission(test::baseScenario().dump(), "m.json");
  m.orbit.inclination_deg = std::nan("");
  const std::vector<Diagnostic> d = validateMissionDiagnostics(m, "gui");
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].code, DiagnosticCode::NotFinite);
  EXPECT_EQ(d[0].pointer, "/orbit/inclination_deg");
  EXPECT_EQ(d[0].keyword, "inclination_deg");
  EXPECT_EQ(validateMission(m, "gui"), std::vector<std::string>{d[0].message()});  // the same lines
}

TEST(DiagnosticText, LastKeyOfPointer) {
  EXPECT_EQ(lastKeyOf("/routes/2/points_deg/0"), "points_deg");
  EXPECT_EQ(lastKeyOf("/a~1b/c~0d"), "c~d");
  EXPECT_EQ(lastKeyOf("/a~1b/3"), "a/b");
  EXPECT_EQ(lastKeyOf(""), "");
  EXPECT_EQ(lastKeyOf("/0"), "");
}

}  // namespace
}  // namespace vizir
