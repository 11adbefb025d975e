// The guidance of a whole mission: for every route, its law's attitude program as a C2 track
// over the route's time span, and sampling of the published quantities (doc/formats.md
// guidance.csv) at any time. Immutable once computed; safe to sample from several threads.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/earth/ellipsoid.hpp"
#include "core/guidance/attitude_law.hpp"
#include "core/guidance/guidance_environment.hpp"
#include "core/guidance/program_angles.hpp"
#include "core/mission/mission.hpp"
#include "core/route/route_curve.hpp"
#include "core/util/progress.hpp"

namespace vizir {

/// One output row: doc/formats.md §4.2's guidance.csv columns, and diagnostics.
struct GuidanceSample {
  double t_s = 0.0;
  int route = -1;
  StateEci eci;
  StateEcef ecef;
  Eigen::Quaterniond q_cam_from_ecef, q_cam_from_eci;
  Eigen::Vector3d w_cam_ecef_rad_s, w_cam_eci_rad_s, eps_cam_eci_rad_s2;
  Geodetic target;            ///< the boresight's ground point (route height)
  ProgramAngles angles;       ///< camera relative to the orbital frame (002 §3.1)
  double range_m = 0.0;       ///< to the target
  double off_nadir_rad = 0.0;
  /// Residual IMV of the reference array (Vx - V*, Vz), m/s, at its centre, left and right edges.
  ImageVelocity residual_centre, residual_left, residual_right;
  /// Per-zone image quality of every array (core/imaging/image_quality.hpp): the worst smear,
  /// px (NaN if a zone's sights miss), and the line rate of the reference array's centre zone.
  /// The camera's line speeds are the guidance's (commandedLineSpeeds); in a simulated sample
  /// (core/simulation) they stay the guidance's, and the smear is that of the actual attitude.
  double smear_max_px = 0.0;
  double line_rate_hz = 0.0;
  std::vector<double> line_speed_m_s;  ///< every zone's commanded line speed (zoneIndex order)
};

/// One stretch of guidance: a route, one leg/strip/look of a route (several entries with the same
/// route_index), or a slew between them (route_index -1, no law, core/guidance/slew.hpp).
struct RouteGuidance {
  int route_index = 0;
  std::string name;
  double t0_s = 0.0, t1_s = 0.0;
  double height_m = 0.0;
  int reference_array = 0;
  std::shared_ptr<const RouteCurve> curve;  ///< path-following routes
  std::shared_ptr<const AttitudeLaw> law;
  AttitudeTrack track;  ///< q_cam_from_ecef, w_cam_ecef (camera axes)
  /// Curve routes: max geodesic curvature and the limit of 000 eq 12 (checked before computing).
  double max_curvature_1_m = 0.0;
  double curvature_limit_1_m = 0.0;
  /// What the user should know but does not refuse the route (e.g. 000 eq 12 exceeded: the
  /// seed's rough estimate of routes that can certainly be imaged), in a user's words.
  std::vector<std::string> warnings;
};

class GuidancePlan;

/// A route without an answer: its index in the file and the message, which names `/routes/N`,
/// the time where it applies and the reason.
struct RouteFailure {
  int route_index = 0;
  std::string message;
  bool no_solution = true;  ///< geometry/dynamics without an answer (else bad input)
};

struct GuidanceOptions {
  /// The options of `--route N`: that route alone, every other option at its default.
  static GuidanceOptions routeOnly(int index) {
    GuidanceOptions o;
    o.only_route = index;
    return o;
  }
  std::optional<int> only_route;  ///< compute one route only
  std::vector<int> left_out;      ///< routes not to compute (the caller says why: the window's invalid routes)
  double node_step_s = 0.5;       ///< spacing of the exact law evaluations
  /// Called on every stretch of a route once it is built (on the plan being built, whose
  /// environment is set); throwing NoSolutionError refuses the route (core/planning: what the
  /// actuators cannot follow).
  std::function<void(const GuidancePlan&, const RouteGuidance&)> check_stretch;
};

class GuidancePlan {
 public:
  /// Throws InputError / NoSolutionError listing every route without an answer (one line each,
  /// naming `/routes/N` and the time); Cancelled on cancel.
  static std::shared_ptr<const GuidancePlan> compute(const Mission& mission,
                                                     const GuidanceOptions& options = {},
                                                     const Progress& progress = {});

  /// Each route stands alone: every route with an answer, in time order and joined by slews; each
  /// one without (its own geometry, an overlap with an earlier route, no slew to it in time) in
  /// `failures`, in file order. Null when no route has an answer. Throws InputError only for the
  /// mission as a whole (no route, a bad only_route, an orbit that cannot be propagated), and
  /// Cancelled.
  static std::shared_ptr<const GuidancePlan> computeEach(const Mission& mission,
                                                         const GuidanceOptions& options,
                                                         const Progress& progress,
                                                         std::vector<RouteFailure>& failures);

  /// A plan from routes built by the caller on `env` (tests, curves not in the scenario format):
  /// the plan takes ownership of env, which the routes' laws may reference.
  static std::shared_ptr<const GuidancePlan> fromRoutes(std::unique_ptr<GuidanceEnvironment> env,
                                                        std::vector<RouteGuidance> routes);

  /// Every stretch in time order: routes' segments and the slews joining consecutive ones.
  const std::vector<RouteGuidance>& routes() const { return routes_; }
  const GuidanceEnvironment& environment() const { return *env_; }
  /// The published state on route k at time t (clamped to the route's span).
  GuidanceSample sample(const RouteGuidance& route, double t_s) const;

 private:
  std::unique_ptr<GuidanceEnvironment> env_;
  std::vector<RouteGuidance> routes_;
};

}  // namespace vizir
