#include "core/guidance/guidance_csv.hpp"

#include <algorithm>
#include <cmath>

#include "core/earth/constants.hpp"

namespace vizir {

const std::vector<std::string>& guidanceCsvColumns() {
  static const std::vector<std::string> cols{
      "t_s", "route",
      "r_ecef_x_m", "r_ecef_y_m", "r_ecef_z_m", "v_ecef_x_m_s", "v_ecef_y_m_s", "v_ecef_z_m_s",
      "q_cam_from_ecef_w", "q_cam_from_ecef_x", "q_cam_from_ecef_y", "q_cam_from_ecef_z",
      "q_cam_from_eci_w", "q_cam_from_eci_x", "q_cam_from_eci_y", "q_cam_from_eci_z",
      "w_cam_eci_x_rad_s", "w_cam_eci_y_rad_s", "w_cam_eci_z_rad_s",
      "eps_cam_eci_x_rad_s2", "eps_cam_eci_y_rad_s2", "eps_cam_eci_z_rad_s2",
      "target_lat_deg", "target_lon_deg", "target_h_m",
      // Ours.
      "r_eci_x_m", "r_eci_y_m", "r_eci_z_m", "v_eci_x_m_s", "v_eci_y_m_s", "v_eci_z_m_s",
      "w_cam_ecef_x_rad_s", "w_cam_ecef_y_rad_s", "w_cam_ecef_z_rad_s",
      "pitch_deg", "roll_deg", "yaw_deg", "off_nadir_deg", "range_m",
      "imv_long_centre_mm_s", "imv_trans_centre_mm_s", "imv_long_left_mm_s",
      "imv_trans_left_mm_s", "imv_long_right_mm_s", "imv_trans_right_mm_s", "smear_max_px",
      "line_rate_hz"};
  return cols;
}

CsvRow guidanceCsvRow(const GuidanceSample& s, const Camera& /*camera*/) {
  CsvRow row;
  row.add(s.t_s).add(s.route);
  for (int i = 0; i < 3; ++i) row.add(s.ecef.r_m[i]);
  for (int i = 0; i < 3; ++i) row.add(s.ecef.v_m_s[i]);
  for (const Eigen::Quaterniond& q : {s.q_cam_from_ecef, s.q_cam_from_eci})
    row.add(q.w()).add(q.x()).add(q.y()).add(q.z());
  for (int i = 0; i < 3; ++i) row.add(s.w_cam_eci_rad_s[i]);
  for (int i = 0; i < 3; ++i) row.add(s.eps_cam_eci_rad_s2[i]);
  row.add(s.target.lat_rad * kRadToDeg).add(s.target.lon_rad * kRadToDeg).add(s.target.h_m);
  for (int i = 0; i < 3; ++i) row.add(s.eci.r_m[i]);
  for (int i = 0; i < 3; ++i) row.add(s.eci.v_m_s[i]);
  for (int i = 0; i < 3; ++i) row.add(s.w_cam_ecef_rad_s[i]);
  row.add(s.angles.pitch_rad * kRadToDeg).add(s.angles.roll_rad * kRadToDeg)
      .add(s.angles.yaw_rad * kRadToDeg).add(s.off_nadir_rad * kRadToDeg).add(s.range_m);
  for (const ImageVelocity& v : {s.residual_centre, s.residual_left, s.residual_right})
    row.add(v.vx_m_s * 1e3).add(v.vz_m_s * 1e3);
  // Per-zone quality: every array and zone, line rate matched at each zone's centre.
  row.add(s.smear_max_px).add(s.line_rate_hz);
  return row;
}

}  // namespace vizir
