// Analytic accuracy estimates of seed 000 §3.3-3.5.
//
// §3.3: per axis i the linearised error obeys J_ii a'' + k_w a' + 2 k_a a = M(t), |M| <= M_max
// (000 §3.2: S = 2 a; the per-axis split assumes J diagonal). With gamma = k_w / (2 J_ii) and
// w_i^2 = 2 k_a / J_ii the bounds are M_max times the L1 norms of the impulse responses of a and
// a' (so they are attained by the worst bang-bang disturbance M = M_max sign h(T - t)):
//   overdamped (gamma > w_i), s = sqrt(k_w^2 - 8 k_a J):
//     |a| <= M_max / (2 k_a),  |a'| <= 2 M_max / sqrt(2 J k_a) ((k_w + s)/(k_w - s))^(-k_w/(2 s))
//   critical (gamma = w_i):
//     |a| <= M_max / (2 k_a),  |a'| <= 4 M_max / (e k_w)
//   underdamped (gamma < w_i), c = coth(pi k_w / (2 sqrt(8 k_a J - k_w^2))):
//     |a| <= M_max c / (2 k_a),
//     |a'| <= M_max / sqrt(2 J k_a) exp(-k_w / sqrt(8 k_a J - k_w^2) arccos(k_w / sqrt(8 k_a J))) (1 + c)
// (re-derived here; they agree with 000 §3.3 and doc/models.md §9. The seed's last step of the
// underdamped rate bound is written "<=" but is an equality: the integral over [-theta, 0] equals
// 1/(1 + a^2) exactly because a sin(theta) = cos(theta).)
//
// §3.4 (near nadir): |dr_p| ~ rho0 |dpsi|; transverse |dV3| ~ f |dpsi| (|w0| + |Omega_E|) + f |dw|
// + V |dpsi|; longitudinal |dV2| ~ f |dpsi| (|w0| + |Omega_E|) + f |dw|  (000: V2^0 = -V is the
// longitudinal image speed, V3^0 = 0 the transverse one).
//
// §3.5 eq 12: w_max ~ sqrt(M0 / max|J_ii - J_jj|) is the body rate at which the gyroscopic term
// w x J w of eq 7 alone would use the whole torque M0; then, imaging within 30 deg of nadir
// (sin zeta >= sqrt(3)/2), kappa <= f 3 sqrt(3) (w_max - 2 Omega_E) / (8 rho V).
#pragma once

#include <array>

#include <Eigen/Core>

#include "core/control/controller_gains.hpp"

namespace vizir {

enum class DampingCase { Overdamped, Critical, Underdamped };

const char* toString(DampingCase c);

struct AxisErrorBound {
  double attitude_rad = 0.0;
  double rate_rad_s = 0.0;
  DampingCase damping = DampingCase::Critical;
};

/// 000 §3.3 for one axis. |gamma^2 - w^2| <= 1e-9 w^2 counts as critical.
AxisErrorBound axisErrorBound(double inertia_kg_m2, const ControllerGains& gains, double max_disturbance_N_m);

struct ErrorBounds {
  Eigen::Vector3d attitude_rad = Eigen::Vector3d::Zero();  ///< per body axis
  Eigen::Vector3d rate_rad_s = Eigen::Vector3d::Zero();
  std::array<DampingCase, 3> damping{DampingCase::Critical, DampingCase::Critical, DampingCase::Critical};
  double attitudeNorm_rad() const { return attitude_rad.norm(); }  ///< bound on |alpha|
  double rateNorm_rad_s() const { return rate_rad_s.norm(); }
};

/// Per axis with J_ii the diagonal of the (true) inertia and M_max per axis.
ErrorBounds errorBounds(const Eigen::Matrix3d& inertia_kg_m2, const ControllerGains& gains,
                         const Eigen::Vector3d& max_disturbance_N_m);

/// 000 §3.4: pointing (ground) error, m.
double pointingErrorEstimate_m(double slant_range_m, double attitude_error_rad);

struct ImvErrorEstimate {
  double longitudinal_m_s = 0.0;  ///< |dV2|, focal plane
  double transverse_m_s = 0.0;    ///< |dV3|
};

/// 000 §3.4: image-motion-velocity errors in the focal plane from the attitude error |dpsi|,
/// the rate error |dw|, the reference rate |w0| and the required image speed V.
ImvErrorEstimate imvErrorEstimate(double focal_length_m, double attitude_error_rad, double rate_error_rad_s,
                                    double reference_rate_rad_s, double image_speed_m_s);

/// 000 §3.5: w_max = sqrt(M0 / max|J_ii - J_jj|) over the diagonal entries (as in the seed);
/// infinite for a spherical body.
double maxRateEstimate_rad_s(double max_torque_N_m, const Eigen::Matrix3d& inertia_kg_m2);

/// 000 eq 12: the largest ground-route curvature (1/m) that can be imaged within 30 deg of nadir.
double curvatureLimit_1_m(double focal_length_m, double max_rate_rad_s, double slant_range_m,
                           double image_speed_m_s);

/// 000 eq 12's limit for a route seen from `range_m` (f, V*: the camera's focal length and image
/// speed; M0 and J: the spacecraft's torque limit and inertia): curvatureLimit_1_m at
/// maxRateEstimate_rad_s. core/route measures a route's curvature; this is what it is held to.
double routeCurvatureLimit_1_m(double focal_length_m, double image_speed_m_s, double range_m,
                               double max_torque_N_m, const Eigen::Matrix3d& inertia_kg_m2);

}  // namespace vizir
