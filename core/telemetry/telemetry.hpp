// Telemetry as read from a file (interfaces.md "Telemetry files"): samples of the position block
// (r, v in ECI = GCRF) and/or the attitude block (q_body_from_eci), at seconds from an epoch.
// Plain data; the readers fill it, replay.hpp processes it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/time/utc_time.hpp"

namespace vizir {

struct TelemetrySample {
  double t_s = 0.0;  ///< elapsed SI seconds since Telemetry::epoch_utc
  int line = 0;      ///< source line, for reports
  bool has_position = false, has_velocity = false, has_attitude = false, has_panel = false;
  Eigen::Vector3d r_eci_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_eci_m_s = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_body_from_eci = Eigen::Quaterniond::Identity();
  double panel_angle_deg = 0.0;
};

struct Telemetry {
  std::string source;                     ///< file name(s), for messages
  std::optional<JulianDate2> epoch_utc;   ///< absent: relative times and no scenario
  std::vector<TelemetrySample> samples;   ///< in file order (not yet sorted or checked)
};

/// Both telemetries on one epoch (a's, else b's), samples concatenated (b shifted onto it).
Telemetry mergeTelemetry(Telemetry a, const Telemetry& b);

}  // namespace vizir
