#include "core/interchange/scene_export.hpp"

#include <algorithm>
#include <cmath>

#include "core/earth/constants.hpp"
#include "core/io/csv_writer.hpp"
#include "core/time/utc_time.hpp"

namespace vizir {
namespace {

Eigen::Quaterniond camFromBody(const Mission& mission) {
  const auto& m = mission.camera.mount_quat_cam_from_body;
  return Eigen::Quaterniond(m[0], m[1], m[2], m[3]).normalized();
}

double orbitPeriod_s(const StateEci& s) {
  const double r = s.r_m.norm(), v2 = s.v_m_s.squaredNorm();
  const double inv_a = 2.0 / r - v2 / kEarthMu_m3_s2;  // vis-viva
  if (!(inv_a > 0.0)) return 0.0;                        // not a closed orbit
  return 2.0 * kPi * std::sqrt(1.0 / (inv_a * inv_a * inv_a) / kEarthMu_m3_s2);
}

// The swath of one array cut into chunks of chunk_s, each judged by its worst smear (sampled at
// the edge points' times). Points where a sight missed are absent (ground_geometry), and a chunk
// without two points on each side is left out.
std::vector<SwathChunk> swathChunks(const GuidancePlan& plan, const RouteGuidance& stretch,
                                    const RouteGround& ground, double chunk_s) {
  std::vector<SwathChunk> out;
  for (size_t a = 0; a < ground.arrays.size(); ++a) {
    const SwathEdges& e = ground.arrays[a];
    size_t i = 0;
    while (i + 1 < e.left.size()) {
      SwathChunk c;
      c.array = static_cast<int>(a);
      c.t0_s = e.left[i].t_s;
      size_t j = i;
      // Consecutive chunks share their boundary point, so the polygons tile the swath.
      while (j < e.left.size() && e.left[j].t_s <= c.t0_s + chunk_s + 1e-9) ++j;
      j = std::max(j, i + 2);
      j = std::min(j, e.left.size());
      for (size_t k = i; k < j; ++k) {
        c.left.push_back(e.left[k]);
        c.right.push_back(e.right[k]);
        const double px = plan.sample(stretch, e.left[k].t_s).smear_max_px;
        c.max_smear_px = worseSmear_px(c.max_smear_px, px);
      }
      c.t1_s = c.left.back().t_s;
      c.verdict = smearVerdict(c.max_smear_px);
      out.push_back(std::move(c));
      i = j - 1;
    }
  }
  return out;
}

}  // namespace

MissionScene gatherMissionScene(const Mission& mission, const MissionPlan& computed, const std::string& name,
                                const SceneExportOptions& options) {
  MissionScene scene;
  scene.name = name;
  scene.epoch_utc = mission.epoch_utc;
  scene.plan = computed.plan;
  const GuidancePlan& plan = *computed.plan;
  const GuidanceEnvironment& env = plan.environment();
  const auto& stretches = plan.routes();
  scene.t0_s = stretches.front().t0_s;
  scene.t1_s = stretches.back().t1_s;
  for (const RouteGuidance& r : stretches) scene.t1_s = std::max(scene.t1_s, r.t1_s);

  for (double t : outputTimes(scene.t0_s, scene.t1_s, options.position_step_s)) {
    const SpacecraftSample sc = env.at(t);
    scene.positions.push_back({t, sc.eci.r_m, sc.ecef.r_m});
  }
  scene.orbit_period_s = orbitPeriod_s(env.at(scene.t0_s).eci);
  scene.ground_track = groundTrack(env, scene.t0_s, scene.t1_s);

  // q_ecef_from_body = q_cam_from_ecef* q_cam_from_body (doc/formats.md §1.5: v_cam = q v q*).
  const Eigen::Quaterniond cam_from_body = camFromBody(mission);
  for (const RouteGuidance& r : stretches)
    for (double t : outputTimes(r.t0_s, r.t1_s, options.attitude_step_s)) {
      if (!scene.attitudes.empty() && t <= scene.attitudes.back().t_s + 1e-9) continue;  // joins
      const GuidanceSample s = plan.sample(r, t);
      Eigen::Quaterniond q = (s.q_cam_from_ecef.conjugate() * cam_from_body).normalized();
      if (!scene.attitudes.empty() && q.dot(scene.attitudes.back().q_ecef_from_body) < 0.0)
        q.coeffs() = -q.coeffs();
      scene.attitudes.push_back({t, q});
    }

  for (size_t k = 0; k < stretches.size(); ++k) {
    const RouteGuidance& r = stretches[k];
    if (r.route_index < 0) {
      SlewScene slew;
      slew.t0_s = r.t0_s, slew.t1_s = r.t1_s;
      if (k > 0) slew.from_route = stretches[k - 1].route_index;
      if (k + 1 < stretches.size()) slew.to_route = stretches[k + 1].route_index;
      // At least four points on a short slew, the ground track's step on a long one.
      const double step_s = std::clamp((r.t1_s - r.t0_s) / 4.0, 1.0, kGroundTrackStep_s);
      slew.sub_satellite = groundTrack(env, r.t0_s, r.t1_s, step_s);
      scene.slews.push_back(std::move(slew));
      continue;
    }
    // A route's legs, strips or looks (several stretches with its index) make one RouteScene;
    // the slews inside it are slews of their own.
    if (scene.routes.empty() || scene.routes.back().route_index != r.route_index) {
      RouteScene rs;
      rs.route_index = r.route_index;
      rs.name = r.name;
      rs.t0_s = r.t0_s;
      scene.routes.push_back(std::move(rs));
    }
    RouteScene& rs = scene.routes.back();
    rs.t1_s = r.t1_s;
    const RouteGround ground = routeGround(plan, r, options.trace_step_s);
    rs.trace.insert(rs.trace.end(), ground.trace.begin(), ground.trace.end());
    for (SwathChunk& c : swathChunks(plan, r, ground, options.swath_chunk_s)) {
      rs.max_smear_px = worseSmear_px(rs.max_smear_px, c.max_smear_px);
      rs.swath.push_back(std::move(c));
    }
  }
  return scene;
}

std::string sceneUtc(const MissionScene& scene, double t_s) {
  return formatUtcIso8601(scene.plan->environment().clock().utc(t_s));
}

}  // namespace vizir
