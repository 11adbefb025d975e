#include "core/simulation/mission_figures.hpp"

#include <algorithm>

namespace vizir {

SimFigures missionFigures(const std::vector<RouteSimulation>& stretches) {
  SimFigures m;
  double total_s = 0.0, saturated_s = 0.0, imaging_s = 0.0, missed_s = 0.0;
  for (const RouteSimulation& s : stretches) {
    const SimFigures& f = s.figures;
    const double d = s.t1_s - s.t0_s;
    total_s += d;
    saturated_s += f.saturated_fraction * d;
    m.max_wheel_momentum_N_m_s = std::max(m.max_wheel_momentum_N_m_s, f.max_wheel_momentum_N_m_s);
    if (s.slew()) continue;
    imaging_s += d;
    missed_s += f.boresight_missed_fraction * d;
    m.max_pointing_error_m = std::max(m.max_pointing_error_m, f.max_pointing_error_m);
    m.max_imv_long_error_m_s = std::max(m.max_imv_long_error_m_s, f.max_imv_long_error_m_s);
    m.max_imv_trans_error_m_s = std::max(m.max_imv_trans_error_m_s, f.max_imv_trans_error_m_s);
    m.max_smear_px = std::max(m.max_smear_px, f.max_smear_px);
    m.max_attitude_error_rad = std::max(m.max_attitude_error_rad, f.max_attitude_error_rad);
    m.max_rate_error_rad_s = std::max(m.max_rate_error_rad_s, f.max_rate_error_rad_s);
  }
  m.saturated_fraction = total_s > 0.0 ? saturated_s / total_s : 0.0;
  m.boresight_missed_fraction = imaging_s > 0.0 ? missed_s / imaging_s : 0.0;
  return m;
}

}  // namespace vizir
