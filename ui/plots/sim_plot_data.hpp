// The closed loop of one route as plot groups (the sim.csv columns of `vizir-cli simulate`),
// each with the analytic bounds of `--summary` as constant series (seed 000 §3.3-3.4):
//   Torques: applied torque per body axis, N m, with the actuator limit (ideal torquer only);
//   Wheel momentum: per wheel, N m s, with the wheels' max_momentum (only with wheels);
//   Pointing error: m, with estimate_pointing_error_m;
//   IMV errors: actual - guidance at the reference array's centre and edges, mm/s, with
//     +-estimate_imv_long_error_mm_s and +-estimate_imv_trans_error_mm_s;
//   Attitude error: arcsec, with bound_attitude_error_arcsec;
//   Rate error: deg/s, with bound_rate_error_deg_s.
// The simulation's rows (every control period) are taken at the plot's times: the row nearest
// to each (exact when the plot step is a multiple of the period).
#pragma once

#include "core/mission/mission.hpp"
#include "core/simulation/route_simulation.hpp"
#include "ui/plots/plot_data.hpp"

namespace vizir::ui {

/// Appends the groups above to `d` (whose t_s is set) from `sim`.
void appendSimulationGroups(PlotData& d, const Mission& mission, const RouteSimulation& sim);

/// Index of the row of `sim` nearest to t (rows sorted by time, at least one).
size_t nearestSimRow(const RouteSimulation& sim, double t_s);

}  // namespace vizir::ui
