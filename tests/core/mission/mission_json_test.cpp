// Scenario parsing beyond the per-rule table: syntax errors, defaults, collection of every
// error, canonical writing and round trips (including a RapidCheck property).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

#include <gtest/gtest.h>

#include "core/mission/mission_json.hpp"
#include "core/mission/mission_names.hpp"
#include "tests/core/mission/mission_test_util.hpp"

#ifdef VIZIR_HAVE_RAPIDCHECK
#include <rapidcheck/gtest.h>
#endif

namespace vizir {
namespace {

using nlohmann::ordered_json;
using test::baseScenario;
using test::diagnosticsOf;
using test::errorsOf;

const char* kMinimal = R"({"format": "vizir-scenario/1", "epoch_utc": "2026-03-20T10:00:00Z",
  "orbit": {"kind": "circular", "altitude_km": 600, "inclination_deg": 97.8, "raan_deg": 131}})";

std::string demoPath() { return std::string(VIZIR_SOURCE_DIR) + "/resources/missions/demo.json"; }

TEST(ScenarioSyntax, ReportsLineAndColumn) {
  const auto e = errorsOf("{\n  \"format\": \"vizir-scenario/1\",\n  \"orbit\": {,}\n}");
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].rfind("m.json: line 3, column 13: JSON syntax error", 0), 0u) << e[0];
}

TEST(ScenarioSyntax, ReportsLineAndColumnOfTruncatedFile) {
  const auto e = diagnosticsOf("{\n\"format\": \"vizir-scenario/1\",\n\"orbit\": {");
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].code, DiagnosticCode::Syntax);
  EXPECT_TRUE(e[0].whole_file);
  EXPECT_EQ(e[0].text.rfind("line 3, column 11: ", 0), 0u) << e[0].text;
}

TEST(ScenarioSyntax, EmptyFile) {
  EXPECT_EQ(errorsOf(""), std::vector<std::string>{"m.json: the file is empty"});
  EXPECT_EQ(errorsOf(" \n\t\n"), std::vector<std::string>{"m.json: the file is empty"});
}

TEST(ScenarioSyntax, OverflowingNumberIsRejectedWithItsPlace) {
  const auto e = diagnosticsOf("{\n  \"format\": 1e999\n}");
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].code, DiagnosticCode::Syntax);
  EXPECT_EQ(e[0].file, "m.json");
  EXPECT_EQ(e[0].text.rfind("line 2, column 13: number out of range (not a finite double): ", 0), 0u) << e[0].text;
}

TEST(ScenarioSyntax, RootMustBeAnObject) {
  EXPECT_EQ(errorsOf("[1, 2]"), std::vector<std::string>{"m.json: /: expected an object, got an array"});
}

TEST(ScenarioErrors, CollectsEveryError) {
  ordered_json j = baseScenario();
  j["camera"]["focal_length_m"] = 0;
  j["orbit"]["altitde_km"] = 1;
  j["routes"][1]["points_deg"][0] = {91.0, 37.0};
  j["simulation"] = {{"step_s", "x"}};
  const auto e = errorsOf(j.dump());
  EXPECT_EQ(e.size(), 4u);
  ScenarioError err(e);
  // what() is every message, one a line (the CLI prints it as is).
  const std::string what = err.what();
  EXPECT_EQ(std::count(what.begin(), what.end(), '\n'), 3);
}

TEST(ScenarioErrors, BadKindReportsOnlyTheKind) {
  // The keys of an unknown route kind are not checked against a guessed kind.
  ordered_json j = baseScenario();
  j["routes"][1]["kind"] = "orthodromik";
  j["routes"][1]["law"] = "optimal";
  const auto e = errorsOf(j.dump());
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].rfind("m.json: /routes/1/kind: unknown route kind", 0), 0u) << e[0];
}

TEST(ScenarioErrors, WrongTypeIsNotAlsoARangeError) {
  ordered_json j = baseScenario();
  j["simulation"] = {{"step_s", "0.5"}};
  EXPECT_EQ(errorsOf(j.dump()),
            std::vector<std::string>{"m.json: /simulation/step_s: expected a number, got a string"});
}

TEST(ScenarioErrors, KeyNamesAreEscapedInPaths) {
  ordered_json j = baseScenario();
  j["camera"]["a/b~c"] = 1;
  const auto e = errorsOf(j.dump());
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0], "m.json: /camera/a~1b~0c: unknown key");
}

TEST(ScenarioLoad, MissingFileNamesTheFile) {
  try {
    loadMission("/nonexistent/dir/mission.json");
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    ASSERT_EQ(e.messages().size(), 1u);
    EXPECT_EQ(e.messages()[0].rfind("/nonexistent/dir/mission.json: cannot read", 0), 0u);
  }
}

TEST(ScenarioDefaults, OmittedKeysTakeTheDefaults) {
  const Mission m = parseMission(kMinimal, "m.json");
  const Mission d;
  EXPECT_EQ(m.ellipsoid, EllipsoidKind::Wgs84);
  EXPECT_EQ(m.orbit.arg_latitude_deg, 0.0);
  EXPECT_TRUE(m.orbit.j2);
  EXPECT_EQ(m.camera.focal_length_m, 6.0);
  ASSERT_EQ(m.camera.arrays.size(), 1u);
  EXPECT_EQ(m.camera.arrays[0].zones, 1);
  EXPECT_EQ(m.camera.mount_quat_cam_from_body, (std::array<double, 4>{1, 0, 0, 0}));
  EXPECT_EQ(m.spacecraft.min_torque_N_m, 0.0);
  EXPECT_EQ(m.spacecraft.residual_dipole_A_m2, (Vec3d{0, 0, 0}));
  EXPECT_FALSE(m.spacecraft.wheels);
  EXPECT_FALSE(m.spacecraft.drag);
  EXPECT_EQ(m.controller.kind, "pd_lyapunov");
  EXPECT_EQ(m.controller.period_s, 0.1);
  EXPECT_FALSE(m.controller.k_a_N_m || m.controller.bandwidth_hz);
  EXPECT_TRUE(m.disturbances.gravity_gradient);
  EXPECT_TRUE(m.disturbances.aerodynamic);
  EXPECT_FALSE(m.disturbances.magnetic);
  EXPECT_EQ(m.disturbances.inertia_error_kg_m2, d.disturbances.inertia_error_kg_m2);
  EXPECT_EQ(m.simulation.step_s, 0.01);
  EXPECT_TRUE(m.routes.empty());
}

TEST(ScenarioDefaults, RouteDefaultsDependOnKind) {
  ordered_json j = baseScenario();
  j["routes"][0].erase("law");
  j["routes"][1].erase("law");
  j["routes"][1].erase("duration_s");
  const Mission m = parseMission(j.dump(), "m.json");
  EXPECT_EQ(m.routes[0].law, LawKind::Alignment);
  EXPECT_EQ(m.routes[1].law, LawKind::RouteFollowing);
  EXPECT_EQ(m.routes[2].law, LawKind::RouteFollowing);
  EXPECT_FALSE(m.routes[1].duration_s);
  EXPECT_EQ(m.routes[1].height_m, 0.0);
  EXPECT_EQ(m.routes[1].reference_array, 0);
  EXPECT_FALSE(m.routes[0].start_yaw_deg);
}

TEST(ScenarioDefaults, PerturbationsEmptyMeansTwoBody) {
  ordered_json j = baseScenario();
  j["orbit"]["perturbations"] = ordered_json::array();
  EXPECT_FALSE(parseMission(j.dump(), "m.json").orbit.j2);
}

TEST(ScenarioValues, KrasovskyIsAccepted) {
  ordered_json j = baseScenario();
  j["ellipsoid"] = "krasovsky";
  EXPECT_EQ(parseMission(j.dump(), "m.json").ellipsoid, EllipsoidKind::Krasovsky);
}

TEST(ScenarioValues, NearlyUnitMountQuaternionIsAccepted) {
  ordered_json j = baseScenario();
  j["camera"]["mount_quat_cam_from_body"] = {1.0, 0.0, 0.0, 1e-3};  // |q| - 1 = 5e-7
  EXPECT_TRUE(errorsOf(j.dump()).empty());
}

TEST(ScenarioValues, IntegralFloatIsAnInteger) {
  ordered_json j = baseScenario();
  j["camera"]["tdi_stages"] = 64.0;
  EXPECT_EQ(parseMission(j.dump(), "m.json").camera.tdi_stages, 64);
}

TEST(ScenarioValues, RoutesMayTouchAndUntimedRoutesDoNotOverlap) {
  ordered_json j = baseScenario();
  j["routes"][1]["start_s"] = 615.0;  // route 0 ends at 615 s
  j["routes"][1].erase("duration_s");
  j["routes"][2]["start_s"] = 616.0;  // route 1 has no duration: no overlap check
  EXPECT_TRUE(errorsOf(j.dump()).empty());
}

TEST(ScenarioValues, OtherOrbitKindsParse) {
  ordered_json j = baseScenario();
  j["orbit"] = {{"kind", "sun_synchronous"}, {"altitude_km", 700.0}, {"ltan_h", 22.5}};
  Mission m = parseMission(j.dump(), "m.json");
  EXPECT_EQ(m.orbit.kind, OrbitKind::SunSynchronous);
  EXPECT_EQ(m.orbit.ltan_h, 22.5);
  j["orbit"] = {{"kind", "keplerian"}, {"a_km", 7000.0},          {"e", 0.01},
                {"inclination_deg", 51.6}, {"raan_deg", 10.0},   {"arg_perigee_deg", 90.0},
                {"true_anomaly_deg", 5.0}};
  m = parseMission(j.dump(), "m.json");
  EXPECT_EQ(m.orbit.kind, OrbitKind::Keplerian);
  EXPECT_EQ(m.orbit.a_km, 7000.0);
  EXPECT_EQ(m.orbit.arg_perigee_deg, 90.0);
}

TEST(ScenarioValidate, InMemoryMissionUsesTheSameRules) {
  Mission m;
  EXPECT_TRUE(validateMission(m, "gui").empty());
  m.camera.focal_length_m = std::nan("");
  m.routes.push_back(RouteSpec{});
  m.routes[0].law = LawKind::RouteFollowing;
  const auto e = validateMission(m, "gui");
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[0], "gui: /camera/focal_length_m: number is not finite");
  EXPECT_EQ(e[1].rfind("gui: /routes/0/law: a track route does not take law \"route_following\"", 0),
            0u);
}

// ---- writing and round trips ----------------------------------------------------------------

void expectFixedPoint(const Mission& m) {
  const std::string text = missionToJson(m);
  const Mission back = parseMission(text, "roundtrip.json");
  EXPECT_EQ(missionToJson(back), text);
}

Mission everyOptionalSet() {
  Mission m = parseMission(baseScenario().dump(), "m.json");
  m.epoch_utc = "2026-03-20T10:00:00.125Z";
  m.ellipsoid = EllipsoidKind::Krasovsky;
  m.orbit.j2 = false;
  m.orbit.raan_deg = 0.1 + 0.2;  // not a short decimal
  m.camera.arrays.push_back({36.0, -36.0, 36.9, 3, "b1"});
  m.camera.mount_quat_cam_from_body = {std::sqrt(0.5), 0.0, std::sqrt(0.5), 0.0};
  m.spacecraft.max_rate_deg_s = 3.0;
  m.spacecraft.wheels = WheelsSpec{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}}, 2e-3, 0.04};
  m.spacecraft.drag = DragSpec{0.25, 2.1, {0.01, -0.02, 0.03}};
  m.spacecraft.residual_dipole_A_m2 = {0.1, 0.0, -0.05};
  m.controller = ControllerSpec{"pd_lyapunov", 0.02, 0.15, std::nullopt, std::nullopt, 0.05};
  m.disturbances = {false, false, true, {{{0.01, 0, 0}, {0, -0.01, 0.001}, {0, 0.001, 0}}}};
  m.simulation = {0.005, {0.1, -0.2, 0.3}, {0.01, 0.02, -0.03}};
  m.routes[0].start_yaw_deg = -4.5;
  m.routes[0].reference_array = 1;
  m.routes[1].height_m = 150.0;
  RouteSpec area;
  area.kind = RouteKind::Area;
  area.law = LawKind::Optimal;
  area.start_s = 1200.0;
  area.duration_s = 300.0;
  area.name = "area \"quoted\" / slash";
  area.polygon_deg = {{50, 30}, {51, 30}, {51, 31.5}};
  area.strip_overlap = 0.25;
  RouteSpec stereo;
  stereo.kind = RouteKind::Stereo;
  stereo.law = LawKind::RouteFollowing;
  stereo.start_s = 1600.0;
  stereo.target_deg = {-33.9, 18.4};
  stereo.convergence_deg = 25.0;
  m.routes.push_back(area);
  m.routes.push_back(stereo);
  return m;
}

TEST(ScenarioRoundTrip, DemoIsAFixedPoint) {
  const Mission m = loadMission(demoPath());
  expectFixedPoint(m);
  const Mission back = parseMission(missionToJson(m), "x");
  EXPECT_EQ(back.orbit.inclination_deg, 97.79);
  EXPECT_EQ(back.camera.arrays.size(), 3u);
  EXPECT_EQ(back.camera.arrays[2].name, "b2");
  EXPECT_EQ(back.camera.arrays[2].z_mm, -36.0);
  EXPECT_EQ(back.spacecraft.min_torque_N_m, 1e-7);
  EXPECT_EQ(*back.controller.bandwidth_hz, 0.1);
  ASSERT_EQ(back.routes.size(), 3u);
  EXPECT_EQ(back.routes[2].law, LawKind::ZeroPitch);
  EXPECT_EQ(back.routes[1].points_deg[1].lon_deg, 7.3);
}

TEST(ScenarioRoundTrip, EveryOptionalFieldSurvives) {
  const Mission m = everyOptionalSet();
  ASSERT_TRUE(validateMission(m, "m").empty());
  expectFixedPoint(m);
  const Mission back = parseMission(missionToJson(m), "x");
  EXPECT_EQ(back.orbit.raan_deg, 0.1 + 0.2);  // exact, not to 15 digits
  EXPECT_EQ(back.epoch_utc, "2026-03-20T10:00:00.125Z");
  EXPECT_EQ(back.ellipsoid, EllipsoidKind::Krasovsky);
  EXPECT_FALSE(back.orbit.j2);
  EXPECT_EQ(back.camera.mount_quat_cam_from_body[0], std::sqrt(0.5));
  ASSERT_TRUE(back.spacecraft.wheels);
  EXPECT_EQ(back.spacecraft.wheels->axes_body[3], (Vec3d{1, 1, 1}));  // stored as given
  EXPECT_EQ(back.spacecraft.drag->cp_offset_m[1], -0.02);
  EXPECT_EQ(*back.controller.k_w_N_m_s, 0.15);
  EXPECT_FALSE(back.controller.bandwidth_hz);
  EXPECT_TRUE(back.disturbances.magnetic);
  EXPECT_EQ(back.disturbances.inertia_error_kg_m2[1][2], 0.001);
  EXPECT_EQ(back.simulation.initial_rate_error_deg_s[2], -0.03);
  EXPECT_EQ(*back.routes[0].start_yaw_deg, -4.5);
  EXPECT_EQ(back.routes[3].name, "area \"quoted\" / slash");
  EXPECT_EQ(back.routes[3].strip_overlap, 0.25);
  EXPECT_EQ(back.routes[4].target_deg.lat_deg, -33.9);
}

TEST(ScenarioRoundTrip, AbsentOptionalsStayAbsent) {
  const std::string text = missionToJson(parseMission(kMinimal, "m.json"));
  for (const char* key : {"max_rate_deg_s", "wheels", "drag", "k_a_N_m", "bandwidth_hz", "name"})
    EXPECT_EQ(text.find(key), std::string::npos) << key;
  EXPECT_EQ(text.rfind("{\n  \"format\": \"vizir-scenario/1\",\n  \"epoch_utc\"", 0), 0u);
}

TEST(ScenarioRoundTrip, SaveThenLoad) {
  const Mission m = everyOptionalSet();
  const std::string path = testing::TempDir() + "vizir_save_test.json";
  saveMission(m, path);
  EXPECT_EQ(missionToJson(loadMission(path)), missionToJson(m));
  std::remove(path.c_str());
}

#ifdef VIZIR_HAVE_RAPIDCHECK
/// A double in [lo, hi] with full-precision digits.
rc::Gen<double> inRange(double lo, double hi) {
  return rc::gen::map(rc::gen::arbitrary<uint32_t>(), [lo, hi](uint32_t u) {
    return lo + (hi - lo) * (static_cast<double>(u) / 4294967295.0);
  });
}

rc::Gen<LatLonDeg> point() {
  return rc::gen::map(rc::gen::pair(inRange(-89.0, 89.0), inRange(-179.0, 359.0)),
                      [](std::pair<double, double> p) { return LatLonDeg{p.first, p.second}; });
}

RC_GTEST_PROP(ScenarioProperty, RandomValidMissionsRoundTrip, ()) {
  Mission m;
  m.orbit.kind = *rc::gen::element(OrbitKind::Circular, OrbitKind::Keplerian,
                                   OrbitKind::SunSynchronous);
  m.orbit.altitude_km = *inRange(150.0, 5000.0);
  m.orbit.inclination_deg = *inRange(0.0, 180.0);
  m.orbit.raan_deg = *rc::gen::arbitrary<double>();  // any finite angle is valid
  RC_PRE(std::isfinite(m.orbit.raan_deg));
  m.orbit.e = *inRange(0.0, 0.5);
  m.orbit.a_km = (6378.137 + 200.0) / (1.0 - m.orbit.e) + *inRange(0.0, 10000.0);
  m.orbit.ltan_h = *inRange(0.0, 23.99);
  m.orbit.j2 = *rc::gen::arbitrary<bool>();
  m.ellipsoid = *rc::gen::element(EllipsoidKind::Wgs84, EllipsoidKind::Krasovsky);
  m.camera.focal_length_m = *inRange(0.1, 10.0);
  m.camera.tdi_stages = *rc::gen::inRange(1, 256);
  m.camera.arrays[0].name = *rc::gen::container<std::string>(rc::gen::inRange('a', 'z'));
  m.camera.arrays[0].x_mm = *inRange(-100.0, 100.0);
  if (*rc::gen::arbitrary<bool>()) m.spacecraft.max_rate_deg_s = *inRange(0.1, 10.0);
  if (*rc::gen::arbitrary<bool>()) m.controller.k_a_N_m = *inRange(1e-3, 1.0);
  if (m.controller.k_a_N_m) m.controller.k_w_N_m_s = *inRange(1e-3, 1.0);
  m.simulation.step_s = m.controller.period_s / *rc::gen::inRange(1, 101);  // a whole number a period
  const int n_routes = *rc::gen::inRange(0, 5);
  double t_s = *inRange(0.0, 100.0);
  for (int i = 0; i < n_routes; ++i) {
    RouteSpec r;
    r.kind = *rc::gen::element(RouteKind::Track, RouteKind::Orthodromic, RouteKind::Curve,
                               RouteKind::Area, RouteKind::Stereo);
    r.law = *rc::gen::element(LawKind::Optimal, defaultLaw(r.kind));
    r.start_s = t_s;
    if (*rc::gen::arbitrary<bool>()) r.duration_s = *inRange(1.0, 100.0);
    t_s += 101.0 + *inRange(0.0, 50.0);
    r.start_roll_deg = *inRange(-90.0, 90.0);
    r.start_pitch_deg = *inRange(-90.0, 90.0);
    const size_t n_points = *rc::gen::inRange(3, 8);
    for (size_t k = 0; k < n_points; ++k) {
      const LatLonDeg p = *point();
      r.points_deg.push_back(p);
      r.polygon_deg.push_back(p);
    }
    r.target_deg = *point();
    r.convergence_deg = *inRange(1.0, 89.0);
    m.routes.push_back(r);
  }
  if (*rc::gen::arbitrary<bool>()) {
    ViewSpec v = defaultViewSpec(
        *rc::gen::element(ViewKind::Orbit, ViewKind::Chase, ViewKind::Sensor, ViewKind::Free));
    v.distance_m = *inRange(6.4e6, 3e8);
    v.azimuth_deg = *inRange(-180.0, 180.0);
    v.elevation_deg = *inRange(-90.0, 90.0);
    v.fov_deg = *inRange(1.0, 120.0);
    v.sensor_fov_deg = *inRange(0.05, 60.0);
    for (size_t k = 0; k < 3; ++k) v.free_eye_eci_m[k] = *inRange(-1e8, 1e8);
    for (size_t k = 0; k < 3; ++k) v.free_up_eci[k] = *inRange(-1.0, 1.0);
    m.view = v;
  }
  RC_PRE(validateMission(m, "rc").empty());  // e.g. two random points may coincide (never, in practice)
  const std::string text = missionToJson(m);
  const Mission back = parseMission(text, "rc.json");
  RC_ASSERT(missionToJson(back) == text);
  RC_ASSERT(back.routes.size() == m.routes.size());
  RC_ASSERT(bool(back.view) == bool(m.view));
}
#endif

}  // namespace
}  // namespace vizir

namespace vizir {
namespace {

TEST(ScenarioErrors, DuplicateKeysAreErrorsWithTheirPath) {
  std::string text = baseScenario().dump();
  // The same key twice at top level and inside routes/1 (after an array and nested objects).
  text.replace(text.find("\"format\""), 0, "\"ellipsoid\": \"wgs84\", ");
  text.replace(text.find("\"law\":\"optimal\""), 0, "\"law\":\"route_following\",");
  const auto e = errorsOf(text);
  ASSERT_EQ(e.size(), 2u) << (e.empty() ? "" : e[0]);
  EXPECT_EQ(e[0], "m.json: /ellipsoid: duplicate key (only one value may be given)");
  EXPECT_EQ(e[1], "m.json: /routes/1/law: duplicate key (only one value may be given)");
}

}  // namespace
}  // namespace vizir
