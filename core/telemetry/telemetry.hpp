// Telemetry as read from a file (doc/formats.md §5): samples of the position block
// (r, v in ECI = GCRF) and/or the attitude block (q_body_from_eci), at seconds from an epoch.
// Plain data; the readers fill it, replay.hpp processes it.
// The attitude is of the spacecraft body unless the sample names a file frame (an AEM's
// REF_FRAME_A/B body frame: SC_BODY_n, INSTRUMENT_n, ...): then q_body_from_eci is of THAT frame
// until attitude_frame.hpp's attitudeToBody() turns it into the spacecraft body's.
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
  /// Index into Telemetry::attitude_frames of the frame q_body_from_eci is of; -1: the body.
  int attitude_frame = -1;
};

/// A body frame named by a file, for the conversion and its messages.
struct TelemetryAttitudeFrame {
  std::string file;     ///< the file that names it
  std::string keyword;  ///< REF_FRAME_A or REF_FRAME_B
  std::string name;     ///< as written, e.g. SC_BODY_1, INSTRUMENT_1
  int line = 0;         ///< the keyword's line
};

/// An orbit state covariance (OEM COVARIANCE block, ODM 502.0-B-2 §5.2.5): 6x6 over
/// (r, v) in GCRF, SI units (m^2, m^2/s, m^2/s^2), at t_s.
struct TelemetryCovariance {
  double t_s = 0.0;
  int line = 0;  ///< its EPOCH line
  Eigen::Matrix<double, 6, 6> P_eci = Eigen::Matrix<double, 6, 6>::Zero();
};

/// 3-sigma of the position along its worst direction, m: 3 sqrt(largest eigenvalue of the
/// position block); nullopt when that block is not positive semi-definite (to 1e-12 relative).
std::optional<double> positionSigma3_m(const TelemetryCovariance& c);

struct Telemetry {
  std::string source;                     ///< file name(s), for messages
  std::optional<JulianDate2> epoch_utc;   ///< absent: relative times and no scenario
  std::vector<TelemetrySample> samples;   ///< in file order (not yet sorted or checked)
  std::vector<TelemetryAttitudeFrame> attitude_frames;  ///< those the samples refer to
  std::vector<TelemetryCovariance> covariances;         ///< in file order
};

/// Both telemetries on one epoch (a's, else b's), samples concatenated (b shifted onto it),
/// b's attitude frames appended.
Telemetry mergeTelemetry(Telemetry a, const Telemetry& b);

}  // namespace vizir
