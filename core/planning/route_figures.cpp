#include "core/planning/route_figures.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/earth/constants.hpp"
#include "core/imaging/image_quality.hpp"
#include "core/io/csv_writer.hpp"
#include "core/mission/mission_names.hpp"

namespace vizir {
std::vector<RouteFigures> routeFigures(const Mission& mission, const MissionPlan& computed, double step_s) {
  std::vector<RouteFigures> out;
  for (const PlannedRoute& pr : computed.routes) {
    RouteFigures f;
    f.route_index = pr.route_index;
    f.name = pr.name;
    const RouteSpec& spec = mission.routes.at(static_cast<size_t>(pr.route_index));
    f.kind = toString(spec.kind);
    f.law = toString(spec.law);
    f.computed = pr.computed() && computed.plan;
    f.error = pr.error;
    f.warnings = pr.warnings;
    f.start_s = pr.t0_s;
    f.duration_s = pr.t1_s - pr.t0_s;
    if (!pr.requested) continue;
    if (!f.computed) {
      f.verdict = "no answer";
      out.push_back(std::move(f));
      continue;
    }
    const GuidancePlan& plan = *computed.plan;
    f.off_nadir_min_deg = std::numeric_limits<double>::infinity();
    f.off_nadir_max_deg = -f.off_nadir_min_deg;
    double bound_att = 0.0, bound_rate = 0.0;
    for (size_t k = pr.first_stretch; k < pr.end_stretch; ++k) {
      const RouteGuidance& stretch = plan.routes()[k];
      if (stretch.route_index < 0) continue;  // a slew inside the route (between looks)
      for (double t : outputTimes(stretch.t0_s, stretch.t1_s, step_s)) {
        const GuidanceSample s = plan.sample(stretch, t);
        f.off_nadir_min_deg = std::min(f.off_nadir_min_deg, s.off_nadir_rad * kRadToDeg);
        f.off_nadir_max_deg = std::max(f.off_nadir_max_deg, s.off_nadir_rad * kRadToDeg);
        f.guidance_smear_px = worseSmear_px(f.guidance_smear_px, s.smear_max_px);
      }
      if (k < computed.simulation.size()) {
        const RouteSimulation& sim = computed.simulation[k];
        const double att = sim.figures.max_attitude_error_rad * kRadToDeg * 3600.0;
        f.sim_smear_px = f.simulated ? worseSmear_px(f.sim_smear_px, sim.figures.max_smear_px) : sim.figures.max_smear_px;
        f.simulated = true;
        f.max_attitude_error_arcsec = std::max(f.max_attitude_error_arcsec, att);
        f.max_rate_error_deg_s = std::max(f.max_rate_error_deg_s, sim.figures.max_rate_error_rad_s * kRadToDeg);
        f.max_pointing_error_m = std::max(f.max_pointing_error_m, sim.figures.max_pointing_error_m);
        f.saturated_fraction = std::max(f.saturated_fraction, sim.figures.saturated_fraction);
        bound_att = std::max(bound_att, sim.analysis.bounds.attitudeNorm_rad() * kRadToDeg * 3600.0);
        bound_rate = std::max(bound_rate, sim.analysis.bounds.rateNorm_rad_s() * kRadToDeg);
      }
    }
    f.bound_attitude_error_arcsec = bound_att;
    f.bound_rate_error_deg_s = bound_rate;
    const double judged = f.simulated ? f.sim_smear_px : f.guidance_smear_px;
    f.verdict = verdictName(smearVerdict(judged));
    out.push_back(std::move(f));
  }
  return out;
}

}  // namespace vizir
