#include "core/telemetry/telemetry.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "core/telemetry/telemetry_time.hpp"

namespace vizir {

std::optional<double> positionSigma3_m(const TelemetryCovariance& c) {
  const Eigen::Matrix3d P = c.P_eci.topLeftCorner<3, 3>();
  if (!P.allFinite()) return std::nullopt;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(P);
  const Eigen::Vector3d ev = es.eigenvalues();  // ascending
  if (ev(0) < -1e-12 * std::abs(ev(2))) return std::nullopt;
  return 3.0 * std::sqrt(std::max(ev(2), 0.0));
}

Telemetry mergeTelemetry(Telemetry a, const Telemetry& b) {
  double shift = 0.0;
  if (!a.epoch_utc) {
    a.epoch_utc = b.epoch_utc;
  } else if (b.epoch_utc) {  // exact to the nanosecond of both epochs (telemetry_time.hpp)
    const auto ta = instantOfUtc(*a.epoch_utc), tb = instantOfUtc(*b.epoch_utc);
    shift = ta && tb ? secondsBetween(*ta, *tb) : secondsBetween(taiFromUtc(*a.epoch_utc), taiFromUtc(*b.epoch_utc));
  }
  const int frame_offset = static_cast<int>(a.attitude_frames.size());
  a.attitude_frames.insert(a.attitude_frames.end(), b.attitude_frames.begin(), b.attitude_frames.end());
  for (TelemetrySample s : b.samples) {
    s.t_s += shift;
    if (s.attitude_frame >= 0) s.attitude_frame += frame_offset;
    a.samples.push_back(s);
  }
  for (TelemetryCovariance c : b.covariances) {
    c.t_s += shift;
    a.covariances.push_back(c);
  }
  a.source += " + " + b.source;
  return a;
}

}  // namespace vizir
