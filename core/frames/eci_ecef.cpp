#include "core/frames/eci_ecef.hpp"

#include "core/earth/constants.hpp"

namespace vizir {

Eigen::Vector3d earthAngularVelocityEcef_rad_s() { return Eigen::Vector3d(0.0, 0.0, kEarthRate_rad_s); }

StateEcef eciToEcef(const StateEci& s, const Eigen::Matrix3d& R) {
  const Eigen::Vector3d w = earthAngularVelocityEcef_rad_s();
  StateEcef o;
  o.r_m = R * s.r_m;
  o.v_m_s = R * s.v_m_s - w.cross(o.r_m);
  o.a_m_s2 = R * s.a_m_s2 - 2.0 * w.cross(o.v_m_s) - w.cross(w.cross(o.r_m));
  return o;
}

StateEci ecefToEci(const StateEcef& s, const Eigen::Matrix3d& R) {
  const Eigen::Vector3d w = earthAngularVelocityEcef_rad_s();
  const Eigen::Matrix3d Rt = R.transpose();
  StateEci o;
  o.r_m = Rt * s.r_m;
  o.v_m_s = Rt * (s.v_m_s + w.cross(s.r_m));
  o.a_m_s2 = Rt * (s.a_m_s2 + 2.0 * w.cross(s.v_m_s) + w.cross(w.cross(s.r_m)));
  return o;
}

StateEcef eciToEcef(const StateEci& s, const EarthRotation& earth, double t_s) {
  return eciToEcef(s, earth.R_ecef_from_eci(t_s));
}

StateEci ecefToEci(const StateEcef& s, const EarthRotation& earth, double t_s) {
  return ecefToEci(s, earth.R_ecef_from_eci(t_s));
}

}  // namespace vizir
