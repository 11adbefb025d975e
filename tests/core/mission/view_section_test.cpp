// The optional "view" section (the 3D view's camera saved with the mission): defaults, exact
// round trips, absence kept absent, in-memory rules. Per-rule paths are in mission_rules_test.cpp.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "core/mission/mission_json.hpp"
#include "tests/core/mission/mission_test_util.hpp"

namespace vizir {
namespace {

using nlohmann::ordered_json;
using test::baseScenario;
using test::errorsOf;

Mission withView(const ordered_json& view) {
  ordered_json j = baseScenario();
  j["view"] = view;
  return parseMission(j.dump(), "m.json");
}

TEST(ViewSection, AbsentStaysAbsent) {
  const Mission m = parseMission(baseScenario().dump(), "m.json");
  EXPECT_FALSE(m.view);
  const std::string text = missionToJson(m);
  EXPECT_EQ(text.find("\"view\""), std::string::npos);
  EXPECT_FALSE(parseMission(text, "x").view);
}

TEST(ViewSection, EmptySectionIsTheDefaultOrbitView) {
  const Mission m = withView(ordered_json::object());
  ASSERT_TRUE(m.view);
  EXPECT_EQ(m.view->kind, ViewKind::Orbit);
  EXPECT_EQ(m.view->distance_m, 2.2e7);
  EXPECT_EQ(m.view->azimuth_deg, 0.0);
  EXPECT_EQ(m.view->elevation_deg, 20.0);
  EXPECT_EQ(m.view->fov_deg, 40.0);
  EXPECT_EQ(m.view->sensor_fov_deg, 3.0);
  EXPECT_EQ(m.view->satellite_scale_m, 3e5);
  EXPECT_EQ(m.view->free_eye_eci_m, (Vec3d{3e7, 0, 0}));
  EXPECT_EQ(m.view->free_up_eci, (Vec3d{0, 0, 1}));
  // Written back with every key of its kind, no free_* keys.
  const ordered_json back = ordered_json::parse(missionToJson(m))["view"];
  EXPECT_EQ(back.size(), 7u);
  EXPECT_EQ(back["kind"], "orbit");
  EXPECT_FALSE(back.contains("free_eye_eci_m"));
}

TEST(ViewSection, ChaseDefaultsToTheCliDistance) {
  EXPECT_EQ(withView({{"kind", "chase"}}).view->distance_m, 2.5e6);
  EXPECT_EQ(withView({{"kind", "chase"}, {"distance_m", 4e5}}).view->distance_m, 4e5);
}

TEST(ViewSection, FreeViewRoundTripsExactly) {
  const ordered_json view = {{"kind", "free"},
                             {"distance_m", 1.1e7},
                             {"azimuth_deg", 0.1 + 0.2},
                             {"elevation_deg", -12.5},
                             {"fov_deg", 33.3},
                             {"sensor_fov_deg", 0.7},
                             {"satellite_scale_m", 1.5e5},
                             {"free_eye_eci_m", {1.2345678901234567e7, -3e6, 4.4e6}},
                             {"free_centre_eci_m", {0, 1e-3, 0}},
                             {"free_up_eci", {0.1, 0.2, 0.97}}};
  const Mission m = withView(view);
  ASSERT_TRUE(m.view);
  EXPECT_EQ(m.view->kind, ViewKind::Free);
  EXPECT_EQ(m.view->azimuth_deg, 0.1 + 0.2);
  EXPECT_EQ(m.view->free_eye_eci_m[0], 1.2345678901234567e7);
  const std::string text = missionToJson(m);
  EXPECT_EQ(ordered_json::parse(text)["view"], view);  // the same keys, order and values
  const Mission back = parseMission(text, "x");
  EXPECT_EQ(missionToJson(back), text);
  EXPECT_EQ(back.view->free_up_eci, (Vec3d{0.1, 0.2, 0.97}));
  EXPECT_EQ(back.view->free_centre_eci_m[1], 1e-3);
}

TEST(ViewSection, EveryKindRoundTrips) {
  for (const char* kind : {"orbit", "chase", "sensor", "free"}) {
    const Mission m = withView({{"kind", kind}, {"azimuth_deg", -170.25}});
    const std::string text = missionToJson(m);
    EXPECT_EQ(missionToJson(parseMission(text, "x")), text) << kind;
    EXPECT_EQ(ordered_json::parse(text)["view"]["kind"], kind);
  }
}

TEST(ViewSection, BadKindReportsOnlyTheKind) {
  ordered_json j = baseScenario();
  j["view"] = {{"kind", "chace"}, {"distance_m", 0}, {"free_up_eci", {0, 0, 0}}};
  const auto e = errorsOf(j.dump());
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0], "m.json: /view/kind: unknown view kind \"chace\" (did you mean chase? "
                  "expected orbit, chase, sensor or free)");
}

TEST(ViewSection, InMemoryNonFiniteValuesAreRejected) {
  Mission m = parseMission(baseScenario().dump(), "m.json");
  m.view = defaultViewSpec(ViewKind::Free);
  m.view->azimuth_deg = std::numeric_limits<double>::quiet_NaN();
  m.view->free_eye_eci_m[2] = std::numeric_limits<double>::infinity();
  const auto e = validateMission(m, "m");
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[0], "m: /view/azimuth_deg: number is not finite");
  EXPECT_EQ(e[1], "m: /view/free_eye_eci_m/2: number is not finite");
}

TEST(ViewSection, BoundaryValuesAreAccepted) {
  EXPECT_NO_THROW(withView({{"elevation_deg", 90}, {"distance_m", 6378137.5}, {"fov_deg", 169.9}}));
  EXPECT_NO_THROW(withView({{"kind", "chase"}, {"elevation_deg", -89.9}, {"distance_m", 1}}));
  EXPECT_NO_THROW(withView({{"kind", "sensor"}, {"elevation_deg", -90}}));
  // An up vector off the line of sight by 1e-5 rad is still an up.
  EXPECT_NO_THROW(withView({{"kind", "free"}, {"free_up_eci", {-1, 1e-5, 0}}}));
}

}  // namespace
}  // namespace vizir
