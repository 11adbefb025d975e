#include "core/opportunity/target_plan.hpp"

#include <algorithm>
#include <map>
#include <sstream>

#include "core/imaging/image_quality.hpp"
#include "core/util/errors.hpp"

namespace vizir {
namespace {

constexpr double kSpanTolerance_s = 0.5;

/// A mission's routes: the scenario's, then the chosen ones in time order.
Mission withRoutes(const Mission& base, const std::vector<RouteSpec>& chosen) {
  Mission m = base;
  std::vector<RouteSpec> sorted = chosen;
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const RouteSpec& a, const RouteSpec& b) { return a.start_s < b.start_s; });
  m.routes.insert(m.routes.end(), sorted.begin(), sorted.end());
  return m;
}

std::string number(double x, int precision = 1) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(precision);
  s << x;
  return s.str();
}

}  // namespace

TargetPlan planTargets(const Mission& mission, const std::vector<TargetSpec>& targets, double t0_s,
                       double t1_s, const Progress& progress) {
  TargetPlan out;
  Progress sub = progress;
  sub.report = [&progress](double f, const std::string& stage) {
    if (progress.report) progress.report(0.3 * f, stage);
  };
  out.opportunities = computeOpportunities(mission, targets, t0_s, t1_s, {}, sub);

  // Candidate windows per target, and the order of the targets.
  std::vector<std::vector<const Opportunity*>> candidates(targets.size());
  std::vector<std::string> why_not(targets.size());
  for (const Opportunity& o : out.opportunities) {
    if (o.quality.verdict == OpportunityVerdict::Ok)
      candidates[o.target].push_back(&o);
    else if (why_not[o.target].empty())
      why_not[o.target] = std::string("window at ") + number(o.window.t0_s) + " s: " +
                          toString(o.quality.verdict) +
                          (o.quality.smear_px ? " (" + number(*o.quality.smear_px, 2) + " px)" : "") +
                          (o.quality.note.empty() ? "" : " (" + o.quality.note + ")");
  }
  std::vector<int> order;
  for (size_t k = 0; k < targets.size(); ++k) {
    if (!candidates[k].empty()) {
      order.push_back(static_cast<int>(k));
      continue;
    }
    const bool any = std::any_of(out.opportunities.begin(), out.opportunities.end(),
                                 [k](const Opportunity& o) { return o.target == static_cast<int>(k); });
    out.unplanned.push_back({static_cast<int>(k),
                             any ? "no window it can be imaged in: " + why_not[k]
                                 : "never within reach in daylight between " + number(t0_s, 0) +
                                       " and " + number(t1_s, 0) + " s"});
  }
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    if (targets[a].priority != targets[b].priority) return targets[a].priority > targets[b].priority;
    return candidates[a].front()->window.t0_s < candidates[b].front()->window.t0_s;
  });

  // Greedy choice: each target's earliest window the guidance accepts with the others.
  const int n_base = static_cast<int>(mission.routes.size());
  PlanningOptions guidance_only;
  guidance_only.simulate = false;
  std::vector<RouteSpec> chosen;
  std::vector<int> chosen_target;
  for (size_t i = 0; i < order.size(); ++i) {
    const int k = order[i];
    progress(0.3 + 0.5 * i / order.size(), "fitting '" + targets[k].name + "'");
    std::string reason;
    bool fitted = false;
    for (const Opportunity* o : candidates[k]) {
      std::vector<RouteSpec> trial = chosen;
      trial.push_back(*o->route);
      const Mission m = withRoutes(mission, trial);
      const MissionPlan p = computeMissionPlan(m, guidance_only);
      // The new route's place in m: after the scenario's, in time order.
      int at = -1;
      for (int r = n_base; r < static_cast<int>(m.routes.size()); ++r)
        if (m.routes[r].name == o->route->name && m.routes[r].start_s == o->route->start_s) at = r;
      bool ok = at >= 0;
      for (int r = 0; r < static_cast<int>(p.routes.size()) && ok; ++r) {
        if (p.routes[r].computed()) continue;
        ok = false;
        reason = "window at " + number(o->window.t0_s) + " s: " + p.routes[r].error;
      }
      if (ok && p.routes[at].t1_s > o->window.t1_s + kSpanTolerance_s) {
        ok = false;
        reason = "window at " + number(o->window.t0_s) + " s: the route ends at " +
                 number(p.routes[at].t1_s) + " s, after the window (" + number(o->window.t1_s) + " s)";
      }
      if (!ok) continue;
      chosen = trial;
      chosen_target.push_back(k);
      fitted = true;
      break;
    }
    if (!fitted) out.unplanned.push_back({k, "no window fits with the targets planned before it: " + reason});
  }

  // The closed loop over the whole plan; routes it cannot fly are taken out.
  PlanningOptions closed_loop;
  closed_loop.simulation.keep_rows = false;
  for (;;) {
    // chosen in time order, so that route index n_base + j is chosen[j]
    std::vector<size_t> idx(chosen.size());
    for (size_t j = 0; j < idx.size(); ++j) idx[j] = j;
    std::stable_sort(idx.begin(), idx.end(), [&](size_t a, size_t b) { return chosen[a].start_s < chosen[b].start_s; });
    std::vector<RouteSpec> sorted;
    std::vector<int> sorted_target;
    for (size_t j : idx) {
      sorted.push_back(chosen[j]);
      sorted_target.push_back(chosen_target[j]);
    }
    chosen = sorted;
    chosen_target = sorted_target;
    out.mission = withRoutes(mission, chosen);
    out.route_targets = chosen_target;
    if (out.mission.routes.empty()) break;
    Progress sp = progress;
    sp.report = [&progress](double f, const std::string& stage) {
      if (progress.report) progress.report(0.8 + 0.2 * f, stage);
    };
    out.computed = computeMissionPlan(out.mission, closed_loop, sp);
    if (chosen.empty()) break;
    // The first stretch the loop could not fly well, and the new route it belongs to.
    int drop = -1;
    std::string reason;
    if (!out.computed.simulation_error.empty() || !out.computed.plan) {
      // The loop as a whole failed: the least important new route goes first.
      drop = static_cast<int>(std::min_element(chosen_target.begin(), chosen_target.end(),
                                               [&](int a, int b) { return targets[a].priority < targets[b].priority; }) -
                              chosen_target.begin());
      reason = out.computed.simulation_error.empty() ? "the plan has no answer" : out.computed.simulation_error;
    }
    static const std::vector<RouteGuidance> kNone;
    const auto& stretches = out.computed.plan ? out.computed.plan->routes() : kNone;
    for (size_t s = 0; s < out.computed.simulation.size() && drop < 0; ++s) {
      const RouteSimulation& rs = out.computed.simulation[s];
      const bool saturated = rs.figures.saturated_fraction > 0.0;
      const bool smeared = !rs.slew() && rs.figures.max_smear_px > kSmearLimit_px;
      if (!saturated && !smeared) continue;
      // A slew belongs to the route it leads to (the next imaging stretch).
      int route = stretches[s].route_index;
      for (size_t u = s; route < 0 && u < stretches.size(); ++u) route = stretches[u].route_index;
      if (route < n_base) continue;  // the scenario's own routes are not ours to drop
      drop = route - n_base;
      reason = saturated ? "the closed loop saturates the actuators " +
                               std::string(rs.slew() ? "on the slew to it" : "on it") + " (" +
                               number(100.0 * rs.figures.saturated_fraction, 1) + " % of " +
                               number(rs.t1_s - rs.t0_s, 1) + " s from " + number(rs.t0_s, 1) + " s)"
                         : "the closed loop's smear is " + number(rs.figures.max_smear_px, 2) +
                               " px, over 0.5 px";
    }
    if (drop < 0) break;
    out.unplanned.push_back({chosen_target[drop], reason});
    chosen.erase(chosen.begin() + drop);
    chosen_target.erase(chosen_target.begin() + drop);
  }
  out.mission.targets = targets;
  std::sort(out.unplanned.begin(), out.unplanned.end(),
            [](const UnplannedTarget& a, const UnplannedTarget& b) { return a.target < b.target; });
  progress(1.0, "plan done");
  return out;
}

}  // namespace vizir
