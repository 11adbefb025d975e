#include "core/planning/mission_plan.hpp"

#include <algorithm>

#include "core/simulation/route_analysis.hpp"
#include "core/util/errors.hpp"

namespace vizir {
namespace {

std::string label(const RouteSpec& r, int k) {
  return "/routes/" + std::to_string(k) + (r.name.empty() ? "" : " ('" + r.name + "')");
}

}  // namespace

std::vector<std::string> MissionPlan::errors() const {
  std::vector<std::string> out;
  for (const PlannedRoute& r : routes)
    if (r.requested && !r.error.empty()) out.push_back(r.error);
  if (!simulation_error.empty()) out.push_back(simulation_error);
  return out;
}

std::vector<std::string> MissionPlan::warnings() const {
  std::vector<std::string> out;
  for (const PlannedRoute& r : routes) out.insert(out.end(), r.warnings.begin(), r.warnings.end());
  return out;
}

int MissionPlan::stretchAt(double t_s) const {
  if (!plan) return -1;
  const auto& s = plan->routes();
  const auto after = std::upper_bound(s.begin(), s.end(), t_s,
                                      [](double t, const RouteGuidance& r) { return t < r.t0_s; });
  if (after == s.begin()) return -1;
  const size_t i = static_cast<size_t>(after - s.begin()) - 1;
  return t_s <= s[i].t1_s ? static_cast<int>(i) : -1;
}

MissionPlan computeMissionPlan(const Mission& mission, const PlanningOptions& options,
                               const Progress& progress) {
  MissionPlan out;
  const int n = static_cast<int>(mission.routes.size());
  out.routes.resize(static_cast<size_t>(n));
  for (int k = 0; k < n; ++k) {
    const RouteSpec& spec = mission.routes[k];
    PlannedRoute& r = out.routes[k];
    r.route_index = k;
    r.name = spec.name;
    r.requested = !options.guidance.only_route || *options.guidance.only_route == k;
    r.t0_s = spec.start_s;
    r.t1_s = spec.start_s + spec.duration_s.value_or(kDefaultTrackDuration_s);
  }

  // The actuators' check on every imaging stretch as it is built: a route they cannot follow is
  // left out of the plan (so the slews join the others) with the reason and its time.
  GuidanceOptions gopt = options.guidance;
  gopt.check_stretch = [&mission](const GuidancePlan& plan, const RouteGuidance& g) {
    const std::string why =
        actuatorShortfall(analyseRoute(mission, plan, g), mission.spacecraft.max_rate_deg_s);
    if (!why.empty()) throw NoSolutionError(why);
  };
  Progress gprogress = progress;
  const bool sim = options.simulate;
  gprogress.report = [&progress, sim](double f, const std::string& stage) {
    if (progress.report) progress.report(sim ? 0.3 * f : f, stage);
  };
  std::vector<RouteFailure> failures;
  out.plan = GuidancePlan::computeEach(mission, gopt, gprogress, failures);
  for (const RouteFailure& f : failures) out.routes.at(f.route_index).error = f.message;

  if (out.plan) {
    const auto& s = out.plan->routes();
    for (size_t i = 0; i < s.size(); ++i) {
      if (s[i].route_index < 0) continue;
      PlannedRoute& r = out.routes.at(s[i].route_index);
      if (r.end_stretch == 0) {
        r.first_stretch = i;
        r.t0_s = s[i].t0_s;
      }
      r.end_stretch = i + 1;
      r.t1_s = s[i].t1_s;
      for (const std::string& w : s[i].warnings)
        r.warnings.push_back(label(mission.routes[r.route_index], r.route_index) + ": " + w);
    }
  }
  if (!sim || !out.plan) return out;

  Progress sprogress = progress;
  sprogress.report = [&progress](double f, const std::string& stage) {
    if (progress.report) progress.report(0.3 + 0.7 * f, stage);
  };
  try {
    out.simulation = simulatePlan(mission, *out.plan, options.simulation, sprogress);
  } catch (const Cancelled&) {
    throw;
  } catch (const InputError& e) {
    out.simulation_error = std::string("simulation: ") + e.what();
  }
  return out;
}

}  // namespace vizir
