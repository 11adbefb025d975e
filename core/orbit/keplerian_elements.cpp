#include "core/orbit/keplerian_elements.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "core/earth/constants.hpp"
#include "core/util/errors.hpp"

namespace vizir {
namespace {
double wrap2pi(double x) {
  x = std::fmod(x, 2.0 * kPi);
  return x < 0 ? x + 2.0 * kPi : x;
}
}  // namespace

StateEci stateFromElements(const KeplerianElements& el, double mu) {
  if (!(el.a_m > 0.0) || !(el.e >= 0.0 && el.e < 1.0))
    throw InputError("orbit elements: need a > 0 and 0 <= e < 1");
  const double p = el.a_m * (1.0 - el.e * el.e);
  const double nu = el.true_anomaly_rad;
  const double r = p / (1.0 + el.e * std::cos(nu));
  // Perifocal position and velocity (Vallado algorithm 9).
  const Eigen::Vector3d r_pqw(r * std::cos(nu), r * std::sin(nu), 0.0);
  const double k = std::sqrt(mu / p);
  const Eigen::Vector3d v_pqw(-k * std::sin(nu), k * (el.e + std::cos(nu)), 0.0);
  // ECI from perifocal = R3(-raan) R1(-i) R3(-argp) (active rotations about Z, X, Z).
  const Eigen::Matrix3d Q = (Eigen::AngleAxisd(el.raan_rad, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(el.i_rad, Eigen::Vector3d::UnitX()) *
                             Eigen::AngleAxisd(el.arg_perigee_rad, Eigen::Vector3d::UnitZ()))
                                .toRotationMatrix();
  StateEci s;
  s.r_m = Q * r_pqw;
  s.v_m_s = Q * v_pqw;
  s.a_m_s2 = -mu * s.r_m / (r * r * r);
  return s;
}

KeplerianElements elementsFromState(const StateEci& s, double mu) {
  const Eigen::Vector3d& r = s.r_m;
  const Eigen::Vector3d& v = s.v_m_s;
  const Eigen::Vector3d h = r.cross(v);
  const Eigen::Vector3d n = Eigen::Vector3d::UnitZ().cross(h);
  const Eigen::Vector3d ev = ((v.squaredNorm() - mu / r.norm()) * r - r.dot(v) * v) / mu;
  KeplerianElements el;
  const double energy = v.squaredNorm() / 2.0 - mu / r.norm();
  el.a_m = -mu / (2.0 * energy);
  el.e = ev.norm();
  el.i_rad = std::acos(std::clamp(h.z() / h.norm(), -1.0, 1.0));
  el.raan_rad = wrap2pi(std::atan2(n.y(), n.x()));
  const double u = argumentOfLatitude_rad(s);
  if (el.e > 1e-12) {
    // true anomaly from e-vector and r, perigee from u
    const double nu = std::atan2(h.normalized().dot(ev.cross(r)) / el.e, ev.dot(r) / el.e);
    el.true_anomaly_rad = wrap2pi(nu);
  } else {
    el.true_anomaly_rad = u;
  }
  el.arg_perigee_rad = wrap2pi(u - el.true_anomaly_rad);
  return el;
}

double argumentOfLatitude_rad(const StateEci& s) {
  const Eigen::Vector3d h = s.r_m.cross(s.v_m_s);
  Eigen::Vector3d n = Eigen::Vector3d::UnitZ().cross(h);
  if (n.norm() < 1e-12 * h.norm()) n = Eigen::Vector3d::UnitX();  // equatorial: from X
  n.normalize();
  const Eigen::Vector3d m = h.normalized().cross(n);  // in plane, 90 deg ahead of the node
  return wrap2pi(std::atan2(s.r_m.dot(m), s.r_m.dot(n)));
}

double raanAboutPole_rad(const StateEci& s, const Eigen::Vector3d& pole) {
  const Eigen::Vector3d z = pole.normalized();
  const Eigen::Vector3d x = (Eigen::Vector3d::UnitX() - z.x() * z).normalized();
  const Eigen::Vector3d y = z.cross(x);
  const Eigen::Vector3d n = z.cross(s.r_m.cross(s.v_m_s));
  return wrap2pi(std::atan2(n.dot(y), n.dot(x)));
}

}  // namespace vizir
