// summary.json of `vizir-cli simulate --summary` (doc/formats.md §4.4): one JSON object.
// Top level: the simulated figures of mission_figures.hpp (maxima over the imaging routes, slews
// excluded; saturated_fraction weighted by duration over the whole span, slews included; the
// key "figures_scope" says so), the analytic bounds and estimates of the imaging routes (the
// largest; curvature limit: the smallest), and "routes": one entry per stretch in time order
// with its index (-1 and "slew": true for a slew), name, span and simulated figures, and for
// imaging stretches the gains, damping cases, M_max per axis and the §3.3-3.5 figures beside.
// Keys (units in names): max_pointing_error_m, max_imv_long_error_mm_s,
// max_imv_trans_error_mm_s, max_smear_px, max_attitude_error_arcsec, bound_attitude_error_arcsec,
// max_rate_error_deg_s, bound_rate_error_deg_s, saturated_fraction, max_curvature_1_m,
// curvature_limit_1_m, estimate_pointing_error_m, estimate_imv_long_error_mm_s,
// estimate_imv_trans_error_mm_s, max_rate_estimate_deg_s, peak_torque_ratio,
// boresight_missed_fraction, max_wheel_momentum_N_m_s.
#pragma once

#include <vector>

#include <nlohmann/json.hpp>

#include "core/simulation/route_simulation.hpp"

namespace vizir {

nlohmann::json routeSummaryJson(const RouteSimulation& sim);
nlohmann::json simulationSummaryJson(const std::vector<RouteSimulation>& sims);

}  // namespace vizir
