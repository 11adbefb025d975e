// What drives the satellite in SceneBuilder's frames (no pixels): the closed loop (the simulated
// attitude is the RouteSimulation's row attitude at a row time, off the guidance by the loop's
// own attitude error, small but nonzero), noise-free telemetry (the guidance's position,
// attitude and footprints within the replay's interpolation error; a gap shows the nadir and
// says so; the "vs plan" line), and simulatedSampleAt's interpolation between rows.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <gtest/gtest.h>

#include "core/mission/mission_json.hpp"
#include "core/simulation/plan_reference.hpp"
#include "core/telemetry/synthesizer.hpp"
#include "core/time/utc_time.hpp"
#include "ui/render/scene_builder.hpp"

namespace vizir::render {
namespace {

double angleBetween(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return a.angularDistance(b);
}

bool hasLineContaining(const SceneState& s, const std::string& text) {
  return std::any_of(s.overlay.begin(), s.overlay.end(),
                     [&](const std::string& l) { return l.find(text) != std::string::npos; });
}

// Route 0 of the demo as the GUI computes it (ui/worker/mission_computation.cpp): its own plan,
// its closed loop with rows every 0.5 s, and noise-free 1 Hz telemetry of the guidance with a
// gap [kGap0, kGap1) (ten periods: longer than the replay's 3-period gap limit).
constexpr double kGap0_s = 580.0, kGap1_s = 590.0;

struct Drives {
  Mission mission = loadMission(VIZIR_SOURCE_DIR "/resources/missions/demo.json");
  std::shared_ptr<const GuidancePlan> plan;
  std::shared_ptr<const RouteSimulation> sim;
  std::unique_ptr<SceneBuilder> builder;
  std::unique_ptr<TelemetryReplay> replay;
  const RouteGuidance& route() const { return plan->routes().front(); }

  Drives() {
    GuidanceOptions g;
    g.only_route = 0;
    plan = GuidancePlan::compute(mission, g, {});
    SimulationOptions so;
    const double period = mission.controller.period_s;
    so.output_step_s = period * std::max(1.0, std::round(0.5 / period));
    sim = std::make_shared<const RouteSimulation>(simulateRoute(mission, *plan, route(), so));
    builder = std::make_unique<SceneBuilder>(
        mission, std::vector<SceneStretch>{{plan, &route(), sim}}, route().t0_s - 60.0,
        route().t1_s + 60.0);

    const Eigen::Quaterniond q_cam_from_body = cameraFromBody(mission.camera);
    SynthOptions o;
    o.t0_s = route().t0_s;
    o.t1_s = route().t1_s;
    o.noise_position_m = o.noise_velocity_m_s = o.noise_attitude_arcsec = 0.0;
    o.gaps_s = {{kGap0_s, kGap1_s}};
    auto truth = [&](double t) {
      TruthSample x;
      const StateEci s = plan->environment().ephemeris().stateAt(t);
      x.r_v_eci = std::make_pair(s.r_m, s.v_m_s);
      if (t >= route().t0_s && t <= route().t1_s)
        x.q_body_from_eci = q_cam_from_body.conjugate() * plan->sample(route(), t).q_cam_from_eci;
      return x;
    };
    const auto epoch = utcToJulianDate(*parseUtcIso8601(mission.epoch_utc));
    replay = std::make_unique<TelemetryReplay>(
        TelemetryReplay::build(synthesizeTelemetry(truth, o, epoch)));  // as TelemetrySession
  }
};

const Drives& drives() {
  static const Drives d;
  return d;
}

TEST(SceneDrives, SimulatedAttitudeIsTheClosedLoopsOffTheGuidanceByItsError) {
  const Drives& d = drives();
  const auto& rows = d.sim->rows;
  ASSERT_GT(rows.size(), 100u);
  double max_angle = 0.0, max_err = 0.0;
  for (size_t i = 10; i < rows.size(); i += rows.size() / 9) {
    const SimRow& row = rows[i];
    const double t = row.actual.t_s;
    const SceneState sim = d.builder->at(t, SceneDrive::Simulation);
    const SceneState gui = d.builder->at(t, SceneDrive::Guidance);
    ASSERT_TRUE(sim.guided);
    EXPECT_TRUE(hasLineContaining(sim, "closed loop"));
    EXPECT_FALSE(hasLineContaining(gui, "closed loop"));
    // At a row time the scene shows the row's attitude.
    EXPECT_LT(angleBetween(sim.q_cam_from_eci, row.actual.q_cam_from_eci), 1e-9);
    // Off the guidance by the loop's attitude error at that instant (the mount is a constant
    // rotation: the angle is the same in body and camera axes).
    const double angle = angleBetween(sim.q_cam_from_eci, gui.q_cam_from_eci);
    EXPECT_NEAR(angle, row.loop.attitude_error_rad, 1e-3 * row.loop.attitude_error_rad + 1e-9);
    max_angle = std::max(max_angle, angle);
    max_err = std::max(max_err, row.loop.attitude_error_rad);
  }
  std::printf("simulated vs guidance attitude: up to %.3g arcsec (loop error up to %.3g arcsec, "
              "route max %.3g arcsec, pointing error max %.2f m)\n",
              max_angle * 206264.8, max_err * 206264.8,
              d.sim->figures.max_attitude_error_rad * 206264.8, d.sim->figures.max_pointing_error_m);
  EXPECT_GT(max_angle, 1e-9);  // nonzero (the demo: disturbances only, ~2e-7 rad): not the guidance
  EXPECT_LT(max_angle, 0.1 * M_PI / 180.0);  // small: it tracks the guidance
  EXPECT_LE(max_angle, d.sim->figures.max_attitude_error_rad * (1 + 1e-6));
  // Footprints and the swath follow the simulated attitude too.
  const double t = rows[rows.size() / 2].actual.t_s;
  const SceneState sim = d.builder->at(t, SceneDrive::Simulation);
  const SceneState gui = d.builder->at(t, SceneDrive::Guidance);
  ASSERT_EQ(sim.footprints.size(), gui.footprints.size());
  ASSERT_FALSE(sim.swath.left_ecef_m.empty());
  const double shift =
      (sim.footprints[0].points_ecef_m[0] - gui.footprints[0].points_ecef_m[0]).norm();
  std::printf("footprint corner simulated vs guidance: %.2f m (pointing error there %.2f m)\n",
              shift, rows[rows.size() / 2].pointing_error_m);
  EXPECT_GT(shift, 0.0);
  EXPECT_LT(shift, 3.0 * d.sim->figures.max_pointing_error_m + 1.0);
}

TEST(SceneDrives, SimulationDriveWithoutASimulationFallsBackToTheGuidance) {
  const Drives& d = drives();
  const SceneBuilder plain(d.mission, std::vector<SceneStretch>{{d.plan, &d.route(), nullptr}},
                           d.route().t0_s, d.route().t1_s);
  const double t = 0.5 * (d.route().t0_s + d.route().t1_s);
  const SceneState s = plain.at(t, SceneDrive::Simulation);
  EXPECT_TRUE(hasLineContaining(s, "not simulated: guidance"));
  EXPECT_LT(angleBetween(s.q_cam_from_eci, plain.at(t).q_cam_from_eci), 1e-12);
}

TEST(SceneDrives, NoiseFreeTelemetryShowsTheGuidance) {
  const Drives& d = drives();
  double max_pos = 0.0, max_att = 0.0, max_fp = 0.0;
  int checked = 0;
  for (double t = d.route().t0_s + 2.25; t < d.route().t1_s - 2.0; t += 3.7) {
    if (t > kGap0_s - 2 && t < kGap1_s + 2) continue;
    const ReplaySample tm = d.replay->at(t);
    ASSERT_TRUE(tm.has_position && tm.has_attitude) << t;
    const SceneState s = d.builder->atTelemetry(tm);
    const SceneState g = d.builder->at(t);
    ASSERT_TRUE(s.guided);
    EXPECT_TRUE(hasLineContaining(s, "telemetry"));
    EXPECT_TRUE(hasLineContaining(s, "vs plan: attitude"));
    max_pos = std::max(max_pos, (s.sat_r_eci_m - g.sat_r_eci_m).norm());
    max_att = std::max(max_att, angleBetween(s.q_cam_from_eci, g.q_cam_from_eci));
    ASSERT_EQ(s.footprints.size(), g.footprints.size());
    for (size_t k = 0; k < s.footprints.size(); ++k) {
      ASSERT_EQ(s.footprints[k].points_ecef_m.size(), g.footprints[k].points_ecef_m.size());
      for (size_t i = 0; i < s.footprints[k].points_ecef_m.size(); ++i)
        max_fp = std::max(max_fp,
                          (s.footprints[k].points_ecef_m[i] - g.footprints[k].points_ecef_m[i]).norm());
    }
    ++checked;
  }
  std::printf("noise-free telemetry vs guidance over %d times: position %.3g m, attitude %.3g "
              "arcsec, footprint points %.3g m\n",
              checked, max_pos, max_att * 206264.8, max_fp);
  EXPECT_GT(checked, 10);
  EXPECT_LT(max_pos, 0.01);
  EXPECT_LT(max_att, 0.01 / 206264.8);  // the MRP spline between 1 Hz samples
  EXPECT_LT(max_fp, 1.0);
}

TEST(SceneDrives, TelemetryGapShowsTheNadirAndSaysGap) {
  const Drives& d = drives();
  const double t = 0.5 * (kGap0_s + kGap1_s);
  const ReplaySample tm = d.replay->at(t);
  ASSERT_TRUE(tm.gap);
  ASSERT_FALSE(tm.has_attitude);
  const SceneState s = d.builder->atTelemetry(tm);
  EXPECT_TRUE(hasLineContaining(s, "attitude: gap (nadir shown)"));
  EXPECT_FALSE(hasLineContaining(s, "vs plan"));
  EXPECT_FALSE(s.guided);
  EXPECT_TRUE(s.footprints.empty());
  // The nadir: the boresight along -r, the camera +X along the ground velocity.
  const Eigen::Vector3d bore = s.boresightEci();
  EXPECT_LT(std::acos(std::clamp(bore.dot(-s.sat_r_eci_m.normalized()), -1.0, 1.0)), 1e-9);
  const Eigen::Vector3d x = s.q_cam_from_eci.conjugate().toRotationMatrix().col(0);
  EXPECT_GT(x.dot(s.sat_v_eci_m_s.normalized()), 0.99);
  // The guidance at that time looks elsewhere (the gap is visible).
  EXPECT_GT(angleBetween(s.q_cam_from_eci, d.builder->at(t).q_cam_from_eci), 1.0 * M_PI / 180);
  EXPECT_TRUE(s.boresight_hits);
}

TEST(SceneDrives, SimulatedSampleInterpolatesBetweenRowsAndNothingOutside) {
  const auto& rows = drives().sim->rows;
  ASSERT_GT(rows.size(), 20u);
  const GuidanceSample& a = rows[20].actual;
  const GuidanceSample& b = rows[21].actual;
  const double t_mid = 0.5 * (a.t_s + b.t_s);
  const auto mid = simulatedSampleAt(*drives().sim, t_mid);
  ASSERT_TRUE(mid);
  EXPECT_DOUBLE_EQ(mid->t_s, t_mid);
  // Half-way along the great arc: half the angle to each end, and on the arc.
  const double ab = angleBetween(a.q_cam_from_eci, b.q_cam_from_eci);
  ASSERT_GT(ab, 1e-9);
  EXPECT_NEAR(angleBetween(a.q_cam_from_eci, mid->q_cam_from_eci), 0.5 * ab, 1e-6 * ab);
  EXPECT_NEAR(angleBetween(mid->q_cam_from_eci, b.q_cam_from_eci), 0.5 * ab, 1e-6 * ab);
  EXPECT_NEAR(angleBetween(a.q_cam_from_ecef, mid->q_cam_from_ecef) +
                  angleBetween(mid->q_cam_from_ecef, b.q_cam_from_ecef),
              angleBetween(a.q_cam_from_ecef, b.q_cam_from_ecef), 1e-12);
  EXPECT_LT((mid->eci.r_m - 0.5 * (a.eci.r_m + b.eci.r_m)).norm(), 1e-6);
  EXPECT_LT((mid->ecef.r_m - 0.5 * (a.ecef.r_m + b.ecef.r_m)).norm(), 1e-6);
  // A quarter of the way: a quarter of the angle.
  const auto quarter = simulatedSampleAt(*drives().sim, a.t_s + 0.25 * (b.t_s - a.t_s));
  ASSERT_TRUE(quarter);
  EXPECT_NEAR(angleBetween(a.q_cam_from_eci, quarter->q_cam_from_eci), 0.25 * ab, 1e-6 * ab);
  // At the rows themselves: the rows; outside them: nothing.
  const auto first = simulatedSampleAt(*drives().sim, rows.front().actual.t_s);
  const auto last = simulatedSampleAt(*drives().sim, rows.back().actual.t_s);
  ASSERT_TRUE(first && last);
  EXPECT_LT(angleBetween(first->q_cam_from_eci, rows.front().actual.q_cam_from_eci), 1e-12);
  EXPECT_LT(angleBetween(last->q_cam_from_eci, rows.back().actual.q_cam_from_eci), 1e-12);
  EXPECT_FALSE(simulatedSampleAt(*drives().sim, rows.front().actual.t_s - 0.01));
  EXPECT_FALSE(simulatedSampleAt(*drives().sim, rows.back().actual.t_s + 0.01));
  EXPECT_FALSE(simulatedSampleAt(RouteSimulation{}, rows.front().actual.t_s));
}

}  // namespace
}  // namespace vizir::render
