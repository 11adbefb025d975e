#include "core/orbit/kepler_ephemeris.hpp"

#include <cmath>

#include "core/earth/constants.hpp"
#include "core/util/errors.hpp"

namespace vizir {
namespace {

// Stumpff functions C(z), S(z) (Curtis eqs 3.52-3.53), series near z = 0.
void stumpff(double z, double& c, double& s) {
  if (std::abs(z) < 1e-3) {
    c = 0.5 - z / 24.0 + z * z / 720.0 - z * z * z / 40320.0;
    s = 1.0 / 6.0 - z / 120.0 + z * z / 5040.0 - z * z * z / 362880.0;
  } else if (z > 0) {
    const double q = std::sqrt(z);
    c = (1.0 - std::cos(q)) / z;
    s = (q - std::sin(q)) / (q * z);
  } else {
    const double q = std::sqrt(-z);
    c = (std::cosh(q) - 1.0) / (-z);
    s = (std::sinh(q) - q) / (q * (-z));
  }
}

}  // namespace

KeplerEphemeris::KeplerEphemeris(const StateEci& state0, double t0_s, double mu)
    : s0_(state0), t0_s_(t0_s), mu_(mu) {
  const double r0 = state0.r_m.norm();
  if (!(r0 > 0.0) || !(mu > 0.0)) throw InputError("Kepler: zero position or mu");
  alpha_ = 2.0 / r0 - state0.v_m_s.squaredNorm() / mu;
  s0_.a_m_s2 = -mu * state0.r_m / (r0 * r0 * r0);
}

StateEci KeplerEphemeris::stateAt(double t_s) const {
  double dt = t_s - t0_s_;
  if (alpha_ > 0.0) {  // elliptic: reduce modulo the period (Kepler's third law)
    const double period = 2.0 * kPi / std::sqrt(mu_ * alpha_ * alpha_ * alpha_);
    dt -= period * std::round(dt / period);
  }
  const double sqmu = std::sqrt(mu_);
  const double r0 = s0_.r_m.norm();
  const double vr0 = s0_.r_m.dot(s0_.v_m_s) / r0;
  // Universal Kepler equation (Curtis eq 3.49) by Newton, initial guess sqrt(mu) |alpha| dt.
  double x = sqmu * std::abs(alpha_) * dt;
  if (alpha_ <= 0.0 || x == 0.0) x = sqmu * dt / r0;
  double c = 0, s = 0;
  for (int it = 0; it < 60; ++it) {
    const double z = alpha_ * x * x;
    stumpff(z, c, s);
    const double f = r0 * vr0 / sqmu * x * x * c + (1.0 - alpha_ * r0) * x * x * x * s +
                     r0 * x - sqmu * dt;
    const double fp = r0 * vr0 / sqmu * x * (1.0 - z * s) + (1.0 - alpha_ * r0) * x * x * c + r0;
    const double step = f / fp;
    x -= step;
    if (std::abs(step) <= 1e-15 * std::max(1.0, std::abs(x))) break;
  }
  const double z = alpha_ * x * x;
  stumpff(z, c, s);
  // Lagrange coefficients (Curtis eqs 3.69).
  const double f = 1.0 - x * x / r0 * c;
  const double g = dt - x * x * x * s / sqmu;
  StateEci out;
  out.r_m = f * s0_.r_m + g * s0_.v_m_s;
  const double r = out.r_m.norm();
  const double fdot = sqmu / (r * r0) * (z * s - 1.0) * x;
  const double gdot = 1.0 - x * x / r * c;
  out.v_m_s = fdot * s0_.r_m + gdot * s0_.v_m_s;
  out.a_m_s2 = -mu_ * out.r_m / (r * r * r);
  return out;
}

}  // namespace vizir
