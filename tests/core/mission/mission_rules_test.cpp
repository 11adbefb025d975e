// One case per scenario rule (core/mission/mission_validate.cpp and mission_parse.cpp): a valid
// base scenario is changed in one place and the parser must report exactly that JSON path with
// the rule's key words.
#include <functional>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/mission/mission_json.hpp"
#include "tests/core/mission/mission_test_util.hpp"

namespace vizir {
namespace {

using nlohmann::ordered_json;
using test::baseScenario;
using test::errorsOf;

struct RuleCase {
  const char* name;
  std::function<void(ordered_json&)> edit;
  const char* path;  ///< the exact JSON pointer of the message
  std::vector<std::string> words;
};

std::ostream& operator<<(std::ostream& os, const RuleCase& c) { return os << c.name; }

class ScenarioRule : public ::testing::TestWithParam<RuleCase> {};

TEST_P(ScenarioRule, ReportsPathAndReason) {
  const RuleCase& c = GetParam();
  ordered_json j = baseScenario();
  c.edit(j);
  const auto problems = test::diagnosticsOf(j.dump());
  ASSERT_FALSE(problems.empty()) << "no error for " << c.name;
  bool found = false;
  for (const Diagnostic& d : problems) {
    if (d.file != "m.json" || d.whole_file || d.pointer != c.path) continue;
    bool all = true;
    for (const auto& w : c.words) all = all && d.text.find(w) != std::string::npos;
    found = found || all;
  }
  std::string all_text;
  for (const Diagnostic& d : problems) all_text += "  " + d.message() + "\n";
  EXPECT_TRUE(found) << "expected a problem at " << c.path << " with the words given; got:\n"
                     << all_text;
}

ordered_json keplerian(double a_km, double e) {
  return {{"kind", "keplerian"}, {"a_km", a_km},          {"e", e},
          {"inclination_deg", 60.0}, {"raan_deg", 10.0}, {"arg_perigee_deg", 0.0},
          {"true_anomaly_deg", 0.0}};
}

ordered_json& route(ordered_json& j, int i) { return j["routes"][i]; }

const RuleCase kCases[] = {
    // top level
    {"format_wrong", [](auto& j) { j["format"] = "vizir-scenario/2"; }, "/format",
     {"unsupported format", "vizir-scenario/1"}},
    {"format_missing", [](auto& j) { j.erase("format"); }, "/format", {"required", "missing"}},
    {"format_not_string", [](auto& j) { j["format"] = 1; }, "/format",
     {"expected a string", "number"}},
    {"epoch_missing", [](auto& j) { j.erase("epoch_utc"); }, "/epoch_utc", {"missing"}},
    {"epoch_bad", [](auto& j) { j["epoch_utc"] = "2026-02-30T10:00:00Z"; }, "/epoch_utc",
     {"not a valid UTC time"}},
    {"ellipsoid_unknown", [](auto& j) { j["ellipsoid"] = "grs80"; }, "/ellipsoid",
     {"unknown ellipsoid", "grs80", "krasovsky"}},
    {"unknown_top_key", [](auto& j) { j["routs"] = ordered_json::array(); }, "/routs",
     {"unknown key", "did you mean routes?"}},
    {"unknown_key_no_guess", [](auto& j) { j["colour"] = 1; }, "/colour", {"unknown key"}},
    {"section_not_object", [](auto& j) { j["camera"] = 5; }, "/camera",
     {"expected an object", "number"}},
    // orbit
    {"orbit_missing", [](auto& j) { j.erase("orbit"); }, "/orbit", {"required", "orbit"}},
    {"orbit_unknown_nested", [](auto& j) { j["orbit"]["altitde_km"] = 600; }, "/orbit/altitde_km",
     {"unknown key", "did you mean altitude_km?"}},
    {"orbit_foreign_key", [](auto& j) { j["orbit"]["a_km"] = 7000; }, "/orbit/a_km",
     {"not a key of a circular orbit"}},
    {"orbit_kind_unknown", [](auto& j) { j["orbit"]["kind"] = "elliptic"; }, "/orbit/kind",
     {"unknown orbit kind", "elliptic"}},
    {"orbit_required_key", [](auto& j) { j["orbit"].erase("altitude_km"); }, "/orbit/altitude_km",
     {"missing"}},
    {"altitude_low", [](auto& j) { j["orbit"]["altitude_km"] = 100; }, "/orbit/altitude_km",
     {"altitude 100", "[150, 40000]"}},
    {"altitude_high", [](auto& j) { j["orbit"]["altitude_km"] = 40001; }, "/orbit/altitude_km",
     {"altitude 40001"}},
    {"inclination", [](auto& j) { j["orbit"]["inclination_deg"] = 180.5; },
     "/orbit/inclination_deg", {"inclination 180.5", "[0, 180]"}},
    {"keplerian_perigee", [](auto& j) { j["orbit"] = keplerian(7000.0, 0.1); }, "/orbit/a_km",
     {"perigee altitude", "below 150"}},
    {"keplerian_e", [](auto& j) { j["orbit"] = keplerian(9000.0, 1.0); }, "/orbit/e",
     {"eccentricity 1", "[0, 1)"}},
    {"keplerian_foreign",
     [](auto& j) {
       j["orbit"] = keplerian(7000.0, 0.0);
       j["orbit"]["ltan_h"] = 10.5;
     },
     "/orbit/ltan_h", {"not a key of a keplerian orbit"}},
    {"sun_sync_too_high",
     [](auto& j) {
       j["orbit"] = {{"kind", "sun_synchronous"}, {"altitude_km", 8000.0}, {"ltan_h", 10.5}};
     },
     "/orbit/altitude_km", {"no sun-synchronous orbit"}},
    {"sun_sync_ltan",
     [](auto& j) {
       j["orbit"] = {{"kind", "sun_synchronous"}, {"altitude_km", 600.0}, {"ltan_h", 24.0}};
     },
     "/orbit/ltan_h", {"24", "[0, 24)"}},
    {"perturbation_unknown", [](auto& j) { j["orbit"]["perturbations"] = {"j3"}; },
     "/orbit/perturbations/0", {"unknown perturbation", "j3"}},
    {"perturbation_twice", [](auto& j) { j["orbit"]["perturbations"] = {"j2", "j2"}; },
     "/orbit/perturbations/1", {"twice"}},
    {"perturbations_not_array", [](auto& j) { j["orbit"]["perturbations"] = "j2"; },
     "/orbit/perturbations", {"expected an array"}},
    // camera
    {"wrong_type", [](auto& j) { j["camera"]["focal_length_m"] = "6"; }, "/camera/focal_length_m",
     {"expected a number, got a string"}},
    {"focal_zero", [](auto& j) { j["camera"]["focal_length_m"] = 0; }, "/camera/focal_length_m",
     {"must be > 0", "0"}},
    {"image_speed", [](auto& j) { j["camera"]["image_speed_mm_s"] = -50; },
     "/camera/image_speed_mm_s", {"must be > 0", "-50"}},
    {"pixel", [](auto& j) { j["camera"]["pixel_um"] = 0.0; }, "/camera/pixel_um", {"> 0"}},
    {"tdi_zero", [](auto& j) { j["camera"]["tdi_stages"] = 0; }, "/camera/tdi_stages",
     {">= 1", "0"}},
    {"tdi_fraction", [](auto& j) { j["camera"]["tdi_stages"] = 1.5; }, "/camera/tdi_stages",
     {"expected an integer", "1.5"}},
    {"arrays_empty", [](auto& j) { j["camera"]["arrays"] = ordered_json::array(); },
     "/camera/arrays", {"at least one"}},
    {"half_length", [](auto& j) { j["camera"]["arrays"][0]["half_length_mm"] = 0; },
     "/camera/arrays/0/half_length_mm", {"> 0"}},
    {"zones", [](auto& j) { j["camera"]["arrays"][0]["zones"] = 0; }, "/camera/arrays/0/zones",
     {">= 1"}},
    {"array_unknown_key", [](auto& j) { j["camera"]["arrays"][0]["half_lenght_mm"] = 1; },
     "/camera/arrays/0/half_lenght_mm", {"did you mean half_length_mm?"}},
    {"mount_norm",
     [](auto& j) { j["camera"]["mount_quat_cam_from_body"] = {1.0, 0.0, 0.0, 2e-3}; },
     "/camera/mount_quat_cam_from_body", {"norm", "not 1"}},
    {"mount_size", [](auto& j) { j["camera"]["mount_quat_cam_from_body"] = {1.0, 0.0, 0.0}; },
     "/camera/mount_quat_cam_from_body", {"4 numbers", "3 elements"}},
    // spacecraft
    {"inertia_asymmetric",
     [](auto& j) { j["spacecraft"]["inertia_kg_m2"][0][1] = 0.01; }, "/spacecraft/inertia_kg_m2",
     {"not symmetric", "[0][1]"}},
    {"inertia_not_pd",
     [](auto& j) {
       j["spacecraft"]["inertia_kg_m2"] = {{1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {0.0, 0.0, -1.0}};
     },
     "/spacecraft/inertia_kg_m2", {"not positive definite"}},
    {"inertia_triangle",
     [](auto& j) {
       j["spacecraft"]["inertia_kg_m2"] = {{1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {0.0, 0.0, 3.0}};
     },
     "/spacecraft/inertia_kg_m2", {"triangle inequality"}},
    {"inertia_shape", [](auto& j) { j["spacecraft"]["inertia_kg_m2"] = {{1.0, 0.0, 0.0}}; },
     "/spacecraft/inertia_kg_m2", {"3x3"}},
    {"inertia_row_type", [](auto& j) { j["spacecraft"]["inertia_kg_m2"][2][2] = true; },
     "/spacecraft/inertia_kg_m2/2/2", {"expected a number", "boolean"}},
    {"max_torque", [](auto& j) { j["spacecraft"]["max_torque_N_m"] = 0; },
     "/spacecraft/max_torque_N_m", {"> 0"}},
    {"min_torque_negative", [](auto& j) { j["spacecraft"]["min_torque_N_m"] = -1e-7; },
     "/spacecraft/min_torque_N_m", {">= 0"}},
    {"min_torque_above_max", [](auto& j) { j["spacecraft"]["min_torque_N_m"] = 1e-3; },
     "/spacecraft/min_torque_N_m", {"below max_torque_N_m"}},
    {"max_rate", [](auto& j) { j["spacecraft"]["max_rate_deg_s"] = 0; },
     "/spacecraft/max_rate_deg_s", {"> 0"}},
    {"wheels_too_few",
     [](auto& j) { j["spacecraft"]["wheels"] = {{"axes", {{1, 0, 0}, {0, 1, 0}}}}; },
     "/spacecraft/wheels/axes", {"at least 3", "got 2"}},
    {"wheels_zero_axis",
     [](auto& j) { j["spacecraft"]["wheels"] = {{"axes", {{1, 0, 0}, {0, 0, 0}, {0, 0, 1}}}}; },
     "/spacecraft/wheels/axes/1", {"zero"}},
    {"wheels_planar",
     [](auto& j) {
       j["spacecraft"]["wheels"] = {{"axes", {{1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, -1, 0}}}};
     },
     "/spacecraft/wheels/axes", {"do not span 3D"}},
    {"wheels_axes_missing", [](auto& j) { j["spacecraft"]["wheels"] = {{"max_torque_N_m", 1e-3}}; },
     "/spacecraft/wheels/axes", {"missing"}},
    {"wheels_momentum",
     [](auto& j) {
       j["spacecraft"]["wheels"] = {{"axes", {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}},
                                    {"max_momentum_N_m_s", -1}};
     },
     "/spacecraft/wheels/max_momentum_N_m_s", {"> 0"}},
    {"drag_cd", [](auto& j) { j["spacecraft"]["drag"] = {{"cd", 0.0}}; }, "/spacecraft/drag/cd",
     {"> 0"}},
    {"dipole_shape", [](auto& j) { j["spacecraft"]["residual_dipole_A_m2"] = {0.0, 0.0}; },
     "/spacecraft/residual_dipole_A_m2", {"3 numbers"}},
    // controller
    {"controller_kind", [](auto& j) { j["controller"]["kind"] = "pid"; }, "/controller/kind",
     {"unknown controller kind", "pid"}},
    {"controller_mixture",
     [](auto& j) { j["controller"]["k_a_N_m"] = 0.02; j["controller"]["k_w_N_m_s"] = 0.1; },
     "/controller", {"not a mixture"}},
    {"controller_half_pair",
     [](auto& j) {
       j["controller"].erase("bandwidth_hz");
       j["controller"].erase("damping");
       j["controller"]["k_a_N_m"] = 0.02;
     },
     "/controller/k_w_N_m_s", {"missing"}},
    {"controller_half_bandwidth", [](auto& j) { j["controller"].erase("damping"); },
     "/controller/damping", {"missing"}},
    {"controller_gain", [](auto& j) { j["controller"]["bandwidth_hz"] = 0; },
     "/controller/bandwidth_hz", {"> 0"}},
    {"controller_period", [](auto& j) { j["controller"]["period_s"] = 0; },
     "/controller/period_s", {"> 0"}},
    // disturbances, simulation
    {"disturbance_bool", [](auto& j) { j["disturbances"] = {{"gravity_gradient", "yes"}}; },
     "/disturbances/gravity_gradient", {"expected true or false", "string"}},
    {"inertia_error_breaks_pd",
     [](auto& j) {
       j["disturbances"] = {
           {"inertia_error_kg_m2", {{-0.8, 0.0, 0.0}, {0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}}}};
     },
     "/disturbances/inertia_error_kg_m2", {"not positive definite"}},
    {"step_above_period", [](auto& j) { j["simulation"] = {{"step_s", 0.2}}; },
     "/simulation/step_s", {"longer than the control period", "0.1"}},
    {"step_zero", [](auto& j) { j["simulation"] = {{"step_s", 0.0}}; }, "/simulation/step_s",
     {"> 0"}},
    // work limits (core/mission/mission_limits.hpp, doc/formats.md §2.11)
    {"step_below_limit", [](auto& j) { j["simulation"] = {{"step_s", 1e-9}}; }, "/simulation/step_s",
     {"below the limit of 0.0001 s", "1e-09"}},
    {"period_below_limit",
     [](auto& j) {
       j["controller"]["period_s"] = 1e-6;
       j["simulation"] = {{"step_s", 1e-6}};
     },
     "/controller/period_s", {"below the limit of 0.0001 s"}},
    {"simulation_steps",  // 2e8 steps: the loop runs from the first start to the last end
     [](auto& j) {
       j["simulation"] = {{"step_s", 1e-4}};
       ordered_json late = route(j, 0);
       late["start_s"] = 20535.0;
       j["routes"].push_back(late);
     },
     "/simulation/step_s", {"takes 2", "steps, beyond the limit of 100000000"}},
    {"control_samples",  // 1e7 control periods kept: beyond 5e6
     [](auto& j) {
       j["controller"]["period_s"] = 1e-3;
       j["simulation"] = {{"step_s", 1e-3}};
       ordered_json late = route(j, 0);
       late["start_s"] = 80000.0;
       j["routes"].push_back(late);
     },
     "/controller/period_s", {"samples, beyond the limit of 5000000"}},
    {"start_beyond_limit", [](auto& j) { route(j, 0)["start_s"] = 1e20; }, "/routes/0/start_s",
     {"1e+20", "beyond the limit of 604800 s"}},
    {"duration_subnormal", [](auto& j) { route(j, 0)["duration_s"] = 1e-320; },
     "/routes/0/duration_s", {"1e-320", "outside the limits [0.5, 86400] s"}},
    {"duration_beyond_limit", [](auto& j) { route(j, 0)["duration_s"] = 1e6; },
     "/routes/0/duration_s", {"outside the limits"}},
    {"zones_beyond_limit", [](auto& j) { j["camera"]["arrays"][0]["zones"] = 2000000000; },
     "/camera/arrays/0/zones", {"beyond the limit of 1000"}},
    // routes: kinds and laws
    {"routes_not_array", [](auto& j) { j["routes"] = ordered_json::object(); }, "/routes",
     {"expected an array"}},
    {"route_kind_unknown", [](auto& j) { route(j, 0)["kind"] = "spiral"; }, "/routes/0/kind",
     {"unknown route kind", "spiral"}},
    {"route_kind_missing", [](auto& j) { route(j, 0).erase("kind"); }, "/routes/0/kind",
     {"missing"}},
    {"track_law_pair", [](auto& j) { route(j, 0)["law"] = "route_following"; }, "/routes/0/law",
     {"track route", "route_following"}},
    {"orthodromic_law_pair", [](auto& j) { route(j, 1)["law"] = "zero_pitch"; }, "/routes/1/law",
     {"orthodromic route", "zero_pitch"}},
    {"curve_law_pair", [](auto& j) { route(j, 2)["law"] = "alignment"; }, "/routes/2/law",
     {"curve route", "alignment"}},
    {"law_unknown", [](auto& j) { route(j, 1)["law"] = "fastest"; }, "/routes/1/law",
     {"unknown law", "fastest", "orthodromic"}},
    {"start_s_missing", [](auto& j) { route(j, 0).erase("start_s"); }, "/routes/0/start_s",
     {"missing"}},
    {"start_s_negative", [](auto& j) { route(j, 0)["start_s"] = -1; }, "/routes/0/start_s",
     {">= 0", "-1"}},
    {"duration_zero", [](auto& j) { route(j, 0)["duration_s"] = 0; }, "/routes/0/duration_s",
     {"> 0"}},
    {"reference_array", [](auto& j) { route(j, 0)["reference_array"] = 3; },
     "/routes/0/reference_array", {"index 3", "camera.arrays"}},
    {"route_name_type", [](auto& j) { route(j, 0)["name"] = 7; }, "/routes/0/name",
     {"expected a string"}},
    // track
    {"track_roll_missing", [](auto& j) { route(j, 0).erase("start_roll_deg"); },
     "/routes/0/start_roll_deg", {"missing"}},
    {"track_roll_range", [](auto& j) { route(j, 0)["start_roll_deg"] = 91; },
     "/routes/0/start_roll_deg", {"roll 91", "[-90, 90]"}},
    {"track_pitch_range", [](auto& j) { route(j, 0)["start_pitch_deg"] = -90.5; },
     "/routes/0/start_pitch_deg", {"pitch -90.5"}},
    {"track_yaw_range", [](auto& j) { route(j, 0)["start_yaw_deg"] = 181; },
     "/routes/0/start_yaw_deg", {"yaw 181"}},
    {"track_foreign_key", [](auto& j) { route(j, 0)["points_deg"] = {{1, 2}, {3, 4}}; },
     "/routes/0/points_deg", {"not a key of a track route"}},
    {"route_unknown_key", [](auto& j) { route(j, 1)["hieght_m"] = 0; }, "/routes/1/hieght_m",
     {"did you mean height_m?"}},
    // points
    {"latitude_91", [](auto& j) { route(j, 1)["points_deg"][0] = {91.0, 37.0}; },
     "/routes/1/points_deg/0", {"latitude 91 is outside [-90, 90]"}},
    {"longitude_360", [](auto& j) { route(j, 1)["points_deg"][1] = {56.0, 360.0}; },
     "/routes/1/points_deg/1", {"longitude 360 is outside [-180, 360)"}},
    {"orthodromic_one_point", [](auto& j) { route(j, 1)["points_deg"] = {{55.0, 37.0}}; },
     "/routes/1/points_deg", {"at least 2 points", "got 1"}},
    {"curve_two_points", [](auto& j) { route(j, 2)["points_deg"] = {{54, 36}, {54.5, 36.8}}; },
     "/routes/2/points_deg", {"at least 3 points"}},
    {"point_shape", [](auto& j) { route(j, 1)["points_deg"][0] = {55.0, 37.0, 0.0}; },
     "/routes/1/points_deg/0", {"[latitude, longitude] pair"}},
    {"point_duplicate", [](auto& j) { route(j, 1)["points_deg"] = {{55, 37}, {55, 37}}; },
     "/routes/1/points_deg/1", {"repeats the previous"}},
    {"point_duplicate_mod_360", [](auto& j) { route(j, 1)["points_deg"] = {{10, -170}, {10, 190}}; },
     "/routes/1/points_deg/1", {"repeats the previous"}},
    {"height_range", [](auto& j) { route(j, 1)["height_m"] = 30000; }, "/routes/1/height_m",
     {"height 30000"}},
    // area and stereo
    {"area_polygon",
     [](auto& j) {
       j["routes"].push_back({{"kind", "area"}, {"start_s", 2000.0},
                              {"polygon_deg", {{50, 30}, {51, 30}}}});
     },
     "/routes/3/polygon_deg", {"at least 3 points"}},
    {"area_overlap",
     [](auto& j) {
       j["routes"].push_back({{"kind", "area"}, {"start_s", 2000.0},
                              {"polygon_deg", {{50, 30}, {51, 30}, {51, 31}}},
                              {"strip_overlap", 1.0}});
     },
     "/routes/3/strip_overlap", {"strip overlap 1", "[0, 1)"}},
    {"stereo_convergence",
     [](auto& j) {
       j["routes"].push_back({{"kind", "stereo"}, {"start_s", 2000.0}, {"target_deg", {50, 30}},
                              {"convergence_deg", 90}});
     },
     "/routes/3/convergence_deg", {"convergence 90", "(0, 90)"}},
    {"stereo_target",
     [](auto& j) {
       j["routes"].push_back({{"kind", "stereo"}, {"start_s", 2000.0}, {"target_deg", {-95, 30}}});
     },
     "/routes/3/target_deg", {"latitude -95"}},
    {"stereo_target_missing",
     [](auto& j) { j["routes"].push_back({{"kind", "stereo"}, {"start_s", 2000.0}}); },
     "/routes/3/target_deg", {"missing"}},
    // sequence
    // Routes in any order (doc/formats.md §2.9): an overlap is refused at the later one,
    // whatever the file's order, naming both pointers.
    {"routes_overlap", [](auto& j) { route(j, 1)["start_s"] = 600; }, "/routes/1/start_s",
     {"/routes/1 (\"ortho\")", "/routes/0 (\"t1\")", "ends at 615", "overlap"}},
    {"routes_overlap_out_of_order", [](auto& j) { route(j, 1)["start_s"] = 500; }, "/routes/0/start_s",
     {"/routes/0 (\"t1\") starts at 535", "/routes/1 (\"ortho\") ends at 560", "overlap"}},
    // view (the optional 3D view section)
    {"view_not_object", [](auto& j) { j["view"] = "orbit"; }, "/view",
     {"expected an object", "string"}},
    {"view_kind_unknown_with_guess", [](auto& j) { j["view"] = {{"kind", "orbt"}}; },
     "/view/kind", {"unknown view kind \"orbt\"", "did you mean orbit?", "sensor or free"}},
    {"view_kind_unknown_no_guess", [](auto& j) { j["view"] = {{"kind", "cockpit"}}; },
     "/view/kind", {"unknown view kind \"cockpit\" (expected orbit, chase, sensor or free)"}},
    {"view_kind_not_string", [](auto& j) { j["view"] = {{"kind", 1}}; }, "/view/kind",
     {"expected a string"}},
    {"view_unknown_key", [](auto& j) { j["view"] = {{"kind", "chase"}, {"distanse_m", 1e6}}; },
     "/view/distanse_m", {"unknown key", "did you mean distance_m?"}},
    {"view_free_key_in_orbit_view",
     [](auto& j) { j["view"] = {{"kind", "orbit"}, {"free_up_eci", {0, 0, 1}}}; },
     "/view/free_up_eci", {"not a key of an orbit view"}},
    {"view_free_key_in_chase_view",
     [](auto& j) { j["view"] = {{"kind", "chase"}, {"free_eye_eci_m", {1, 0, 0}}}; },
     "/view/free_eye_eci_m", {"not a key of a chase view"}},
    {"view_distance_not_number", [](auto& j) { j["view"] = {{"distance_m", "far"}}; },
     "/view/distance_m", {"expected a number, got a string"}},
    {"view_orbit_distance_inside_earth", [](auto& j) { j["view"] = {{"distance_m", 6e6}}; },
     "/view/distance_m", {"exceed the Earth's radius 6378137 m, got 6000000", "inside the Earth"}},
    {"view_chase_distance_zero",
     [](auto& j) { j["view"] = {{"kind", "chase"}, {"distance_m", 0}}; }, "/view/distance_m",
     {"must be > 0, got 0"}},
    {"view_elevation_above_90", [](auto& j) { j["view"] = {{"elevation_deg", 90.5}}; },
     "/view/elevation_deg", {"elevation 90.5 is outside [-90, 90]"}},
    {"view_elevation_below_minus_90",
     [](auto& j) { j["view"] = {{"kind", "chase"}, {"elevation_deg", -91}}; },
     "/view/elevation_deg", {"elevation -91 is outside [-90, 90]"}},
    {"view_chase_looking_along_up",
     [](auto& j) { j["view"] = {{"kind", "chase"}, {"elevation_deg", 90}}; },
     "/view/elevation_deg", {"a chase view at elevation 90 looks along its up"}},
    {"view_fov_zero", [](auto& j) { j["view"] = {{"fov_deg", 0}}; }, "/view/fov_deg",
     {"field of view 0 is outside (0, 170)"}},
    {"view_fov_170", [](auto& j) { j["view"] = {{"fov_deg", 170}}; }, "/view/fov_deg",
     {"field of view 170 is outside (0, 170)"}},
    {"view_sensor_fov_negative",
     [](auto& j) { j["view"] = {{"kind", "sensor"}, {"sensor_fov_deg", -1}}; },
     "/view/sensor_fov_deg", {"field of view -1 is outside (0, 170)"}},
    {"view_satellite_scale_zero", [](auto& j) { j["view"] = {{"satellite_scale_m", 0}}; },
     "/view/satellite_scale_m", {"must be > 0, got 0"}},
    {"view_free_vector_short",
     [](auto& j) { j["view"] = {{"kind", "free"}, {"free_eye_eci_m", {1, 2}}}; },
     "/view/free_eye_eci_m", {"expected an array of 3 numbers"}},
    {"view_free_vector_element_not_number",
     [](auto& j) { j["view"] = {{"kind", "free"}, {"free_up_eci", {0, "z", 1}}}; },
     "/view/free_up_eci/1", {"expected a number, got a string"}},
    {"view_free_eye_is_centre",
     [](auto& j) {
       j["view"] = {{"kind", "free"}, {"free_eye_eci_m", {1e7, 0, 0}},
                    {"free_centre_eci_m", {1e7, 0, 0}}};
     },
     "/view/free_centre_eci_m", {"the centre is the eye"}},
    {"view_free_up_zero",
     [](auto& j) { j["view"] = {{"kind", "free"}, {"free_up_eci", {0, 0, 0}}}; },
     "/view/free_up_eci", {"up vector is zero"}},
    {"view_free_up_parallel",
     [](auto& j) {  // default eye (3e7, 0, 0) looking at the centre: -x is along the sight line
       j["view"] = {{"kind", "free"}, {"free_up_eci", {-2, 0, 0}}};
     },
     "/view/free_up_eci", {"parallel to the line of sight"}},
};

INSTANTIATE_TEST_SUITE_P(AllRules, ScenarioRule, ::testing::ValuesIn(kCases),
                         [](const auto& case_info) { return std::string(case_info.param.name); });

TEST(ScenarioRules, BaseScenarioIsValid) { EXPECT_TRUE(errorsOf(baseScenario().dump()).empty()); }

}  // namespace
}  // namespace vizir
