// Test references and environments for the closed-loop tests (independent of the orbit and
// guidance code on purpose).
#pragma once

#include <cmath>

#include <Eigen/Geometry>

#include "core/control/closed_loop.hpp"
#include "core/earth/constants.hpp"

namespace vizir::test {

inline Eigen::Matrix3d seed_inertia() {
  Eigen::Matrix3d j;
  j << 0.7, 0.002, 0.005, 0.002, 0.579, 0.009, 0.005, 0.009, 0.5;
  return j;
}

inline const Eigen::Quaterniond& q0_ref() {
  static const Eigen::Quaterniond q = Eigen::Quaterniond(0.8, 0.2, -0.4, 0.3).normalized();
  return q;
}

inline ReferenceAttitudeFn constant_reference() {
  return [](double) { return ReferenceAttitude{q0_ref(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()}; };
}

/// Rotation at a constant rate about a fixed axis n: q(t) = exp(-w t n) (x) q0, w = rate n.
inline ReferenceAttitudeFn constant_rate_reference(const Eigen::Vector3d& w_rad_s) {
  return [w_rad_s](double t) {
    const double a = w_rad_s.norm();
    const Eigen::Quaterniond q(Eigen::AngleAxisd(-a * t, w_rad_s / a));
    return ReferenceAttitude{(q * q0_ref()).normalized(), w_rad_s, Eigen::Vector3d::Zero()};
  };
}

/// Rest-to-rest slew by `angle` about n in T seconds: theta = angle (t/T - sin(2 pi t/T)/(2 pi)).
inline ReferenceAttitudeFn slew_reference(const Eigen::Vector3d& n, double angle_rad, double T) {
  return [n, angle_rad, T](double t) {
    const double tc = std::min(std::max(t, 0.0), T);
    const double th = angle_rad * (tc / T - std::sin(2 * M_PI * tc / T) / (2 * M_PI));
    const bool in = t > 0.0 && t < T;
    const double thd = in ? angle_rad / T * (1 - std::cos(2 * M_PI * t / T)) : 0.0;
    const double thdd = in ? angle_rad / T * (2 * M_PI / T) * std::sin(2 * M_PI * t / T) : 0.0;
    const Eigen::Quaterniond q(Eigen::AngleAxisd(-th, n.normalized()));
    return ReferenceAttitude{(q * q0_ref()).normalized(), thd * n.normalized(), thdd * n.normalized()};
  };
}

/// Coning: D = R_B(t) R_A(t), R_A = R(-w1 t n1), R_B = R(-w2 t n2). Then D' = -[w]x D with
/// w = w2 n2 + R_B w1 n1 and w' = -(w2 n2) x (R_B w1 n1): a rate that turns in reference axes.
inline ReferenceAttitudeFn coning_reference(double w1, const Eigen::Vector3d& n1, double w2,
                                            const Eigen::Vector3d& n2) {
  return [=](double t) {
    const Eigen::Quaterniond qa(Eigen::AngleAxisd(-w1 * t, n1.normalized()));
    const Eigen::Quaterniond qb(Eigen::AngleAxisd(-w2 * t, n2.normalized()));
    const Eigen::Vector3d b = qb * (w1 * n1.normalized());
    return ReferenceAttitude{(qb * qa * q0_ref()).normalized(), w2 * n2.normalized() + b,
                             -(w2 * n2.normalized()).cross(b)};
  };
}

/// Circular orbit of radius r, inclination i, in ECI; ECEF turns about Z at Omega_E.
inline OrbitEnvironmentFn circular_orbit(double r_m = 6978137.0, double incl_rad = 97.8 * M_PI / 180) {
  return [=](double t) {
    const double n = std::sqrt(kEarthMu_m3_s2 / (r_m * r_m * r_m));
    const double u = n * t;
    OrbitEnvironment e;
    const Eigen::Vector3d p(std::cos(u), std::sin(u) * std::cos(incl_rad), std::sin(u) * std::sin(incl_rad));
    const Eigen::Vector3d v(-std::sin(u), std::cos(u) * std::cos(incl_rad), std::cos(u) * std::sin(incl_rad));
    e.r_eci_m = r_m * p;
    e.v_eci_m_s = r_m * n * v;
    e.R_ecef_from_eci = Eigen::AngleAxisd(-kEarthRate_rad_s * t, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    return e;
  };
}

inline Mat3d to_mat3(const Eigen::Matrix3d& m) {
  Mat3d out;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out[i][j] = m(i, j);
  return out;
}

/// No disturbances, no dead band, a torque limit far away: the ideal loop of 000 eq 8.
struct IdealSetup {
  SpacecraftSpec spacecraft;
  ControllerSpec controller;
  DisturbancesSpec disturbances;
  SimulationSpec simulation;
  IdealSetup() {
    spacecraft.max_torque_N_m = 10.0;
    spacecraft.min_torque_N_m = 0.0;
    disturbances.gravity_gradient = disturbances.aerodynamic = disturbances.magnetic = false;
  }
};

}  // namespace vizir::test
