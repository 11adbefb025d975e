// sim.csv (doc/formats.md): guidance.csv's columns (guidance_csv.hpp) with the SIMULATED attitude,
// rate and acceleration, and as target the actual boresight's ground point; then (README
// "Output columns"), torques and momenta in body axes:
//   torque_{x,y,z}_N_m        torque the actuators apply to the body
//   torque_cmd_{x,y,z}_N_m    the controller's command (000 eq 7), before limits and dead band
//   dist_{x,y,z}_N_m          total disturbance torque; dist_gg_*, dist_aero_*, dist_mag_* per kind
//   wheel_h_{x,y,z}_N_m_s     wheel momentum in body axes; wheel_h_max_N_m_s max |h_i| of a wheel
//   pointing_error_m          actual boresight ground point to the guidance target
//   imv_long_error_mm_s, imv_trans_error_mm_s   actual - guidance IMV at the reference array's
//                             centre; *_left_*, *_right_* the same at its edges
//   attitude_error_arcsec, rate_error_deg_s     |alpha| and |omega_rel| against the guidance
//   saturated                 1 when a torque or momentum limit acted in the following period
#pragma once

#include <string>
#include <vector>

#include "core/io/csv_writer.hpp"
#include "core/simulation/route_simulation.hpp"

namespace vizir {

const std::vector<std::string>& simCsvColumns();
CsvRow simCsvRow(const SimRow& row, const Camera& camera);

}  // namespace vizir
