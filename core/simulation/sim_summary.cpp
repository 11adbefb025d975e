#include "core/simulation/sim_summary.hpp"

#include <algorithm>

#include "core/earth/constants.hpp"
#include "core/simulation/mission_figures.hpp"

namespace vizir {
namespace {

constexpr double kArcsecPerRad = kRadToDeg * 3600.0;

// Keys whose worst value over routes is the smallest (all others: the largest).
bool smallestIsWorst(const std::string& key) { return key == "curvature_limit_1_m"; }

nlohmann::json figuresJson(const SimFigures& f) {
  nlohmann::json j;
  j["max_pointing_error_m"] = f.max_pointing_error_m;
  j["max_imv_long_error_mm_s"] = f.max_imv_long_error_m_s * 1e3;
  j["max_imv_trans_error_mm_s"] = f.max_imv_trans_error_m_s * 1e3;
  j["max_smear_px"] = f.max_smear_px;
  j["max_attitude_error_arcsec"] = f.max_attitude_error_rad * kArcsecPerRad;
  j["max_rate_error_deg_s"] = f.max_rate_error_rad_s * kRadToDeg;
  j["saturated_fraction"] = f.saturated_fraction;
  j["boresight_missed_fraction"] = f.boresight_missed_fraction;
  j["max_wheel_momentum_N_m_s"] = f.max_wheel_momentum_N_m_s;
  return j;
}

nlohmann::json analysisJson(const RouteAnalysis& a) {
  nlohmann::json j;
  j["bound_attitude_error_arcsec"] = a.bounds.attitudeNorm_rad() * kArcsecPerRad;
  j["bound_rate_error_deg_s"] = a.bounds.rateNorm_rad_s() * kRadToDeg;
  j["max_curvature_1_m"] = a.max_curvature_1_m;
  j["curvature_limit_1_m"] = a.curvature_limit_1_m;
  j["estimate_pointing_error_m"] = a.pointing_error_estimate_m;
  j["estimate_imv_long_error_mm_s"] = a.imv_error_estimate.longitudinal_m_s * 1e3;
  j["estimate_imv_trans_error_mm_s"] = a.imv_error_estimate.transverse_m_s * 1e3;
  j["max_rate_estimate_deg_s"] = a.max_rate_estimate_rad_s * kRadToDeg;
  j["peak_torque_ratio"] = a.peak_torque_ratio;
  return j;
}

}  // namespace

nlohmann::json routeSummaryJson(const RouteSimulation& s) {
  nlohmann::json j = figuresJson(s.figures);
  if (s.slew()) return j;
  j.update(analysisJson(s.analysis));
  return j;
}

nlohmann::json simulationSummaryJson(const std::vector<RouteSimulation>& sims) {
  nlohmann::json top = figuresJson(missionFigures(sims));
  top["figures_scope"] =
      "maxima over the imaging routes (slews excluded); saturated_fraction: share of the whole "
      "simulated time, slews included; boresight_missed_fraction: of the imaging routes' time";
  nlohmann::json routes = nlohmann::json::array();
  for (const RouteSimulation& s : sims) {
    nlohmann::json r = routeSummaryJson(s);
    r["route"] = s.route_index;
    r["name"] = s.name;
    r["t0_s"] = s.t0_s;
    r["t1_s"] = s.t1_s;
    if (s.slew()) {
      r["slew"] = true;
      routes.push_back(r);
      continue;
    }
    const nlohmann::json analysis = analysisJson(s.analysis);  // items() must not outlive it
    for (const auto& [key, value] : analysis.items()) {
      const double v = value.get<double>();
      if (!top.contains(key)) top[key] = v;
      else if (smallestIsWorst(key)) top[key] = std::min(top[key].get<double>(), v);
      else top[key] = std::max(top[key].get<double>(), v);
    }
    r["k_a_N_m"] = s.analysis.gains.k_a_N_m;
    r["k_w_N_m_s"] = s.analysis.gains.k_w_N_m_s;
    nlohmann::json damping = nlohmann::json::array();
    for (DampingCase c : s.analysis.bounds.damping) damping.push_back(toString(c));
    r["damping"] = damping;
    const Eigen::Vector3d& m = s.analysis.max_unmodelled_torque_N_m;
    r["max_unmodelled_torque_N_m"] = {m.x(), m.y(), m.z()};
    routes.push_back(r);
  }
  top["routes"] = routes;
  return top;
}

}  // namespace vizir
