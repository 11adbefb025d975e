#include "core/simulation/sim_csv.hpp"

#include "core/earth/constants.hpp"
#include "core/guidance/guidance_csv.hpp"

namespace vizir {

const std::vector<std::string>& simCsvColumns() {
  static const std::vector<std::string> cols = [] {
    std::vector<std::string> c = guidanceCsvColumns();
    for (const char* base : {"torque", "torque_cmd", "dist", "dist_gg", "dist_aero", "dist_mag"})
      for (const char* axis : {"x", "y", "z"}) c.push_back(std::string(base) + "_" + axis + "_N_m");
    for (const char* axis : {"x", "y", "z"}) c.push_back(std::string("wheel_h_") + axis + "_N_m_s");
    for (const char* name :
         {"wheel_h_max_N_m_s", "pointing_error_m", "imv_long_error_mm_s", "imv_trans_error_mm_s",
          "imv_long_error_left_mm_s", "imv_trans_error_left_mm_s", "imv_long_error_right_mm_s",
          "imv_trans_error_right_mm_s", "attitude_error_arcsec", "rate_error_deg_s", "saturated"})
      c.push_back(name);
    return c;
  }();
  return cols;
}

CsvRow simCsvRow(const SimRow& r, const Camera& camera) {
  CsvRow row = guidanceCsvRow(r.actual, camera);
  const ClosedLoopSample& s = r.loop;
  auto add3 = [&row](const Eigen::Vector3d& v) { row.add(v.x()).add(v.y()).add(v.z()); };
  add3(s.torque_applied_N_m);
  add3(s.torque_commanded_N_m);
  add3(s.disturbance_total_N_m);
  add3(s.disturbance.gravity_gradient_N_m);
  add3(s.disturbance.aerodynamic_N_m);
  add3(s.disturbance.magnetic_N_m);
  add3(s.wheel_momentum_body_N_m_s);
  row.add(s.wheel_momentum_N_m_s.size() ? s.wheel_momentum_N_m_s.cwiseAbs().maxCoeff() : 0.0);
  row.add(r.pointing_error_m);
  for (const ImageVelocity& v : {r.imv_error_centre, r.imv_error_left, r.imv_error_right})
    row.add(v.vx_m_s * 1e3).add(v.vz_m_s * 1e3);
  row.add(s.attitude_error_rad * kRadToDeg * 3600.0).add(s.rate_error_rad_s * kRadToDeg);
  row.add(s.saturated ? 1 : 0);
  return row;
}

}  // namespace vizir
