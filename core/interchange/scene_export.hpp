// What a mission's scene holds for other viewers (CesiumJS through CZML, Google Earth and QGIS
// through KML), gathered once from the computed plan so both writers show the same things: the
// satellite's inertial positions and body attitude, the ground track, each route's boresight
// trace and swath (in chunks coloured by the smear verdict), and the slews.
#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "core/imaging/image_quality.hpp"
#include "core/mission/mission.hpp"
#include "core/planning/ground_geometry.hpp"
#include "core/planning/mission_plan.hpp"

namespace vizir {

struct TimedPosition {
  double t_s = 0.0;
  Eigen::Vector3d r_eci_m, r_ecef_m;
};

/// The body's attitude as CZML wants it: the rotation taking body axes to Earth-fixed axes,
/// v_ecef = q_ecef_from_body v_body q_ecef_from_body*, hemisphere kept from sample to sample.
struct TimedAttitude {
  double t_s = 0.0;
  Eigen::Quaterniond q_ecef_from_body;
};

/// A stretch of one array's swath: the left ends then the right ends (same times).
struct SwathChunk {
  double t0_s = 0.0, t1_s = 0.0;
  int array = 0;
  std::vector<GeoTimePoint> left, right;
  double max_smear_px = 0.0;  ///< NaN when a sight of the chunk missed the Earth
  SmearVerdict verdict = SmearVerdict::Pass;
};

struct RouteScene {
  int route_index = 0;
  std::string name;
  double t0_s = 0.0, t1_s = 0.0;
  std::vector<GeoTimePoint> trace;  ///< the boresight's ground points (route stretches only)
  std::vector<SwathChunk> swath;
  double max_smear_px = 0.0;
  /// The name shown for it: its own, else "Route N".
  std::string label() const { return name.empty() ? "Route " + std::to_string(route_index) : name; }
};

struct SlewScene {
  double t0_s = 0.0, t1_s = 0.0;
  int from_route = -1, to_route = -1;  ///< file indices of the routes it joins (-1: none)
  std::vector<GeoTimePoint> sub_satellite;
};

struct MissionScene {
  std::string name;        ///< the document's name (the scenario file's stem)
  std::string epoch_utc;   ///< ISO 8601, the origin of every t_s
  double t0_s = 0.0, t1_s = 0.0;
  std::vector<TimedPosition> positions;   ///< every position_step_s over [t0, t1]
  std::vector<TimedAttitude> attitudes;   ///< every attitude_step_s over each stretch
  std::vector<GeoTimePoint> ground_track;
  std::vector<RouteScene> routes;         ///< computed routes, in time order
  std::vector<SlewScene> slews;
  double orbit_period_s = 0.0;  ///< osculating, at t0 (for the viewers' orbit path)
  std::shared_ptr<const GuidancePlan> plan;  ///< its clock gives the UTC of any t_s
};

struct SceneExportOptions {
  double position_step_s = 10.0;
  double attitude_step_s = 1.0;
  double trace_step_s = 1.0;
  double swath_chunk_s = 10.0;  ///< one polygon (one colour) per this much of a swath
};

/// Gathers the scene of a computed plan (computed.plan not null).
MissionScene gatherMissionScene(const Mission& mission, const MissionPlan& computed, const std::string& name,
                                const SceneExportOptions& options = {});

/// The UTC text of t_s after the scene's epoch ("YYYY-MM-DDTHH:MM:SS.ffffffZ").
std::string sceneUtc(const MissionScene& scene, double t_s);

}  // namespace vizir
