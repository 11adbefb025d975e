// Telemetry synthesiser for tests and demos: samples a known truth every
// period, adds GNSS-like position/velocity noise and star-tracker-like attitude noise (white,
// Gaussian, per axis), leaves out the gaps, optionally flips quaternion signs at random. The
// truth comes from a callback, so the guidance plan (vizir-cli synth-telemetry), a closed-loop
// simulation or a test's analytic motion can all drive it. Deterministic for a given seed.
#pragma once

#include <functional>
#include <optional>
#include <utility>
#include <vector>

#include "core/telemetry/telemetry.hpp"

namespace vizir {

struct TruthSample {
  std::optional<std::pair<Eigen::Vector3d, Eigen::Vector3d>> r_v_eci;  ///< m, m/s
  std::optional<Eigen::Quaterniond> q_body_from_eci;
};

struct SynthOptions {
  double t0_s = 0.0, t1_s = 0.0, period_s = 1.0;
  double noise_position_m = 5.0;      ///< sigma per axis
  double noise_velocity_m_s = 0.05;   ///< sigma per axis
  double noise_attitude_arcsec = 10.0;  ///< sigma per axis (small rotation)
  std::vector<std::pair<double, double>> gaps_s;  ///< [from, to) without samples
  bool random_sign_flips = false;
  unsigned seed = 1;
};

Telemetry synthesizeTelemetry(const std::function<TruthSample(double)>& truth,
                              const SynthOptions& options,
                              const std::optional<JulianDate2>& epoch_utc);

}  // namespace vizir
