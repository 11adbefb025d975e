#include "core/control/error_bounds.hpp"

#include <cmath>
#include <limits>

#include "core/earth/constants.hpp"
#include "core/util/errors.hpp"

namespace vizir {

const char* toString(DampingCase c) {
  switch (c) {
    case DampingCase::Overdamped: return "overdamped";
    case DampingCase::Critical: return "critical";
    case DampingCase::Underdamped: return "underdamped";
  }
  return "?";
}

AxisErrorBound axisErrorBound(double J, const ControllerGains& g, double m_max) {
  const double ka = g.k_a_N_m;
  const double kw = g.k_w_N_m_s;
  if (!(J > 0.0) || !(ka > 0.0) || !(kw > 0.0)) throw InputError("axis_error_bound: J, k_a, k_w must be positive");
  m_max = std::abs(m_max);
  AxisErrorBound b;
  const double disc = kw * kw - 8.0 * ka * J;  // = 4 J^2 (gamma^2 - w^2)
  const double root = std::sqrt(2.0 * J * ka);  // = J w_i
  if (std::abs(disc) <= 1e-9 * 8.0 * ka * J) {
    b.damping = DampingCase::Critical;
    b.attitude_rad = m_max / (2.0 * ka);
    b.rate_rad_s = 4.0 * m_max / (M_E * kw);
  } else if (disc > 0.0) {
    b.damping = DampingCase::Overdamped;
    const double s = std::sqrt(disc);
    b.attitude_rad = m_max / (2.0 * ka);
    // log form: ((kw+s)/(kw-s))^(-kw/(2s)) without overflow for kw >> s
    b.rate_rad_s = 2.0 * m_max / root * std::exp(-kw / (2.0 * s) * std::log((kw + s) / (kw - s)));
  } else {
    b.damping = DampingCase::Underdamped;
    const double p = std::sqrt(-disc);
    const double c = 1.0 / std::tanh(M_PI * kw / (2.0 * p));
    b.attitude_rad = m_max * c / (2.0 * ka);
    b.rate_rad_s = m_max / root * std::exp(-kw / p * std::acos(kw / std::sqrt(8.0 * ka * J))) * (1.0 + c);
  }
  return b;
}

ErrorBounds errorBounds(const Eigen::Matrix3d& inertia_kg_m2, const ControllerGains& gains,
                         const Eigen::Vector3d& max_disturbance_N_m) {
  ErrorBounds out;
  for (int i = 0; i < 3; ++i) {
    const AxisErrorBound b = axisErrorBound(inertia_kg_m2(i, i), gains, max_disturbance_N_m(i));
    out.attitude_rad(i) = b.attitude_rad;
    out.rate_rad_s(i) = b.rate_rad_s;
    out.damping[i] = b.damping;
  }
  return out;
}

double pointingErrorEstimate_m(double slant_range_m, double attitude_error_rad) {
  return slant_range_m * std::abs(attitude_error_rad);
}

ImvErrorEstimate imvErrorEstimate(double f, double dpsi, double dw, double w0, double v) {
  const double common = f * std::abs(dpsi) * (std::abs(w0) + kEarthRate_rad_s) + f * std::abs(dw);
  return {common, common + std::abs(v) * std::abs(dpsi)};
}

double maxRateEstimate_rad_s(double max_torque_N_m, const Eigen::Matrix3d& J) {
  double d = 0.0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) d = std::max(d, std::abs(J(i, i) - J(j, j)));
  if (d == 0.0) return std::numeric_limits<double>::infinity();
  return std::sqrt(max_torque_N_m / d);
}

double curvatureLimit_1_m(double f, double w_max, double rho, double v) {
  return f * 3.0 * std::sqrt(3.0) * (w_max - 2.0 * kEarthRate_rad_s) / (8.0 * rho * v);
}

double routeCurvatureLimit_1_m(double focal_length_m, double image_speed_m_s, double range_m,
                               double max_torque_N_m, const Eigen::Matrix3d& inertia_kg_m2) {
  return curvatureLimit_1_m(focal_length_m, maxRateEstimate_rad_s(max_torque_N_m, inertia_kg_m2),
                             range_m, image_speed_m_s);
}

}  // namespace vizir
