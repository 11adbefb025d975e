#include "core/telemetry/replay_csv.hpp"

namespace vizir {

const std::vector<std::string>& replayCsvColumns() {
  static const std::vector<std::string> c = {
      "t_s", "time_utc", "r_eci_x_m", "r_eci_y_m", "r_eci_z_m", "v_eci_x_m_s", "v_eci_y_m_s",
      "v_eci_z_m_s", "q_body_from_eci_w", "q_body_from_eci_x", "q_body_from_eci_y",
      "q_body_from_eci_z", "w_body_eci_x_rad_s", "w_body_eci_y_rad_s", "w_body_eci_z_rad_s", "gap",
      // ours, after the contract's (replay.hpp):
      "q_orbital_from_eci_w", "q_orbital_from_eci_x", "q_orbital_from_eci_y", "q_orbital_from_eci_z",
      "sun_eci_x", "sun_eci_y", "sun_eci_z", "moon_eci_x", "moon_eci_y", "moon_eci_z",
      "sun_orbital_x", "sun_orbital_y", "sun_orbital_z", "moon_orbital_x", "moon_orbital_y",
      "moon_orbital_z"};
  return c;
}

void appendReplayCsvRow(CsvRow& row, const ReplaySample& s, const MissionClock* clock) {
  row.add(s.t_s);
  if (clock) row.add(formatUtcIso8601(clock->utc(s.t_s)));
  else row.empty();
  for (int k = 0; k < 3; ++k) s.has_position ? row.add(s.eci.r_m[k]) : row.empty();
  for (int k = 0; k < 3; ++k) s.has_position ? row.add(s.eci.v_m_s[k]) : row.empty();
  const Eigen::Quaterniond& q = s.attitude.q_body_from_eci;
  for (double x : {q.w(), q.x(), q.y(), q.z()}) s.has_attitude ? row.add(x) : row.empty();
  for (int k = 0; k < 3; ++k) s.has_attitude ? row.add(s.attitude.w_body_eci_rad_s[k]) : row.empty();
  row.add(s.gap ? 1 : 0);
  const Eigen::Quaterniond& qo = s.q_orbital_from_eci;
  for (double x : {qo.w(), qo.x(), qo.y(), qo.z()}) s.has_orbital_frame ? row.add(x) : row.empty();
  for (const Eigen::Vector3d* v : {&s.sun_eci, &s.moon_eci, &s.sun_orbital, &s.moon_orbital})
    for (int k = 0; k < 3; ++k) s.has_sky ? row.add((*v)[k]) : row.empty();
}

}  // namespace vizir
