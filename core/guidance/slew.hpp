// A slew (001's "spatial turn manoeuvre") between the end of one route and the start of the
// next: attitude, rate and acceleration matched at both ends, so the whole guidance is C2.
//
// In ECI, with Lambda_a the attitude (q_eci_from_cam) at the slew's start, the relative
// rotation Delta(t) = conj(Lambda_a) o Lambda(t) is written in modified Rodrigues parameters
// (core/math/mrp.hpp) as a quintic sigma(t) on [0, T] through sigma, sigma', sigma'' at both
// ends (sigma(0) = 0; the end set with |sigma(T)| <= 1; derivatives from 001 eqs 4-5 with the
// camera's inertial rate and acceleration). The rate and acceleration follow analytically from
// sigma (core/math/mrp.hpp), and the result is sampled into an AttitudeTrack of q_cam_from_ecef
// whose first and last nodes are the routes' own end samples, bit for bit.
//
// Limits, checked every T/400: |w| <= max_rate and |J eps_b + w_b x J w_b| <= max_torque, with
// w_b, eps_b the body rate and acceleration (camera mount applied), J the inertia.
#pragma once

#include <array>
#include <optional>

#include "core/guidance/attitude_track.hpp"
#include "core/guidance/guidance_environment.hpp"

namespace vizir {

struct SlewLimits {
  Eigen::Matrix3d inertia_kg_m2 = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d R_body_from_cam = Eigen::Matrix3d::Identity();
  double max_torque_N_m = 1e-3;
  std::optional<double> max_rate_rad_s;
  static SlewLimits fromMission(const Mission& m);
};

/// End state of a route, camera relative to ECEF (a node of its AttitudeTrack).
struct SlewEnd {
  double t_s = 0.0;
  AttitudeSample cam_ecef;
};

struct SlewPeaks {
  double max_rate_rad_s = 0.0;
  double max_torque_N_m = 0.0;
  bool within(const SlewLimits& l) const;
};

class Slew {
 public:
  Slew(const GuidanceEnvironment& env, const SlewEnd& from, const SlewEnd& to);
  /// Rate and torque peaks over the slew.
  SlewPeaks peaks(const SlewLimits& limits) const;
  /// The camera's attitude relative to ECI at t (q_cam_from_eci, w_cam_eci, eps_cam_eci).
  AttitudeSample inertialAt(double t_s) const;
  /// Track of q_cam_from_ecef, w_cam_ecef (nodes every <= node_step_s).
  AttitudeTrack track(double node_step_s) const;
  double duration_s() const { return T_; }

 private:
  const GuidanceEnvironment& env_;
  SlewEnd from_, to_;
  double T_;
  Eigen::Quaterniond lambda_a_;               ///< q_eci_from_cam at the start
  std::array<Eigen::Vector3d, 6> c_;           ///< sigma(t) = sum c_k (t / T)^k
};

/// The slew from `from` to `to`; InputError when it breaks the limits, saying how long the
/// gap would have to be (the same end states, longer durations) and how much time is missing.
Slew planSlew(const GuidanceEnvironment& env, const SlewEnd& from, const SlewEnd& to,
              const SlewLimits& limits);

/// Shortest duration (to 0.1%) for which the slew between these end states, the end moved in
/// time by the duration change, stays within the limits; NoSolutionError if none up to 1 day.
double minimumSlewDuration_s(const GuidanceEnvironment& env, const SlewEnd& from,
                             const SlewEnd& to, const SlewLimits& limits);

/// Camera state relative to ECEF <-> relative to ECI at time t (doc/formats.md §1.5 conventions).
AttitudeSample camEciFromCamEcef(const GuidanceEnvironment& env, double t_s, const AttitudeSample& a);
AttitudeSample camEcefFromCamEci(const GuidanceEnvironment& env, double t_s, const AttitudeSample& a);

}  // namespace vizir
