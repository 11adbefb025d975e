// Telemetry against the plan (the GUI's "Telemetry" dock): at each time, how far the
// replayed motion is from the guidance plan, in the spacecraft's terms:
//   attitude: the angle of q_err = q_body_from_eci(telemetry) * q_body_from_eci(plan)^-1, the
//     rotation from the planned body axes to the telemetered ones (body axes through the camera
//     mount: q_body_from_eci(plan) = q_cam_from_body^-1 * q_cam_from_eci of the plan's sample);
//   rate: |w_tm - R(q_err) w_plan|, both body rates relative to ECI, in the telemetered body axes;
//   position: |r_tm - r_plan| (ECI).
// The plan's guidance covers routes and slews; where neither the plan nor a telemetry block is
// there, that figure is absent. Qt-free; a GUI plots the series.
#pragma once

#include <vector>

#include "core/guidance/guidance_plan.hpp"
#include "core/telemetry/replay.hpp"

namespace vizir {

struct Discrepancy {
  double t_s = 0.0;
  bool has_attitude = false, has_position = false;
  double attitude_angle_rad = 0.0;
  Eigen::Vector3d attitude_error_body_rad = Eigen::Vector3d::Zero();  ///< rotation vector of q_err
  double rate_difference_rad_s = 0.0;
  double position_difference_m = 0.0;
};

/// The plan's stretch (route or slew) containing t, or nullptr.
const RouteGuidance* planStretchAt(const GuidancePlan& plan, double t_s);

/// Against one guidance sample (at tm.t_s).
Discrepancy discrepancyAgainst(const ReplaySample& tm, const GuidanceSample& g,
                               const Eigen::Quaterniond& q_cam_from_body);

Discrepancy discrepancyAt(const ReplaySample& tm, const GuidancePlan& plan,
                          const Eigen::Quaterniond& q_cam_from_body);

/// Every step_s over the replay's span (step_s > 0; at most max_samples samples, the step
/// widened to fit).
std::vector<Discrepancy> discrepancySeries(const TelemetryReplay& replay, const GuidancePlan& plan,
                                           const Eigen::Quaterniond& q_cam_from_body, double step_s,
                                           size_t max_samples = 20000);

}  // namespace vizir
