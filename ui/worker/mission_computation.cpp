#include "ui/worker/mission_computation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "core/mission/mission_json.hpp"
#include "core/util/errors.hpp"

namespace vizir::ui {
namespace {

constexpr double kMargin_s = 300.0;      // ground track shown before/after the routes
constexpr double kEmptySpan_s = 6000.0;  // about one orbit when there is no route

// The route a validation message is about ("mission: /routes/3/points_deg: ..."), or -1.
int routeOfMessage(const std::string& message, const std::string& label) {
  const std::string head = label + ": /routes/";
  if (message.compare(0, head.size(), head) != 0) return -1;
  const char* p = message.c_str() + head.size();
  char* end = nullptr;
  const long k = std::strtol(p, &end, 10);
  return end != p && (*end == '/' || *end == ':' || *end == ' ') ? static_cast<int>(k) : -1;
}

// A route's rows over its stretches, in one RouteSimulation (its first imaging stretch's
// analysis and figures).
std::shared_ptr<const RouteSimulation> routeSimulation(const std::vector<StretchOutcome>& stretches) {
  if (stretches.empty() || !stretches.front().simulation) return nullptr;
  if (stretches.size() == 1) return stretches.front().simulation;
  auto merged = std::make_shared<RouteSimulation>(*stretches.front().simulation);
  merged->rows.clear();
  for (const StretchOutcome& s : stretches) {
    if (!s.simulation) return nullptr;
    merged->rows.insert(merged->rows.end(), s.simulation->rows.begin(), s.simulation->rows.end());
  }
  merged->t1_s = stretches.back().simulation->t1_s;
  return merged;
}

}  // namespace

const StretchOutcome* RouteOutcome::stretchAt(double t_s) const {
  if (stretches.empty()) return nullptr;
  for (const StretchOutcome& s : stretches)
    if (t_s <= s.guidance->t1_s) return &s;
  return &stretches.back();
}

GuidanceSample RouteOutcome::sampleAt(double t_s) const {
  return plan->sample(*stretchAt(t_s)->guidance, t_s);
}

int ComputeResult::routeAt(double t_s) const {
  for (size_t k = 0; k < routes.size(); ++k)
    if (routes[k].guidance && t_s >= routes[k].t0_s && t_s <= routes[k].t1_s)
      return static_cast<int>(k);
  return -1;
}

PlanningOptions windowPlanningOptions(const Mission& mission) {
  const double period = mission.controller.period_s;
  PlanningOptions o;
  o.simulation.output_step_s = period * std::max(1.0, std::round(kSimOutputStep_s / period));
  return o;
}

std::shared_ptr<const ComputeResult> computeMission(const Mission& mission,
                                                    const Progress& progress) {
  auto out = std::make_shared<ComputeResult>();
  out->mission = mission;
  progress(0.0, "validation");
  const std::string label = "mission";
  out->errors = validateMission(mission, label);
  const int n = static_cast<int>(mission.routes.size());
  out->routes.resize(static_cast<size_t>(n));
  for (int k = 0; k < n; ++k) {
    const RouteSpec& spec = mission.routes[k];
    out->routes[k].t0_s = spec.start_s;
    out->routes[k].t1_s = spec.start_s + spec.duration_s.value_or(60.0);
  }
  // Each route stands alone: an invalid route is left out with its messages; an error outside
  // the routes leaves nothing to compute.
  PlanningOptions options = windowPlanningOptions(mission);
  bool whole_mission_invalid = false, orbit_invalid = false;
  for (const std::string& e : out->errors) {
    const int k = routeOfMessage(e, label);
    if (k < 0 || k >= n) {
      whole_mission_invalid = true;
      for (const char* key : {"/orbit", "/epoch", "/ellipsoid"})
        if (e.compare(label.size() + 2, std::string(key).size(), key) == 0) orbit_invalid = true;
      if (e.compare(0, label.size() + 2, label + ": ") != 0) orbit_invalid = true;
      continue;
    }
    RouteOutcome& o = out->routes[k];
    o.error += (o.error.empty() ? "" : "\n") + e.substr(label.size() + 2);
    if (std::find(options.guidance.left_out.begin(), options.guidance.left_out.end(), k) ==
        options.guidance.left_out.end())
      options.guidance.left_out.push_back(k);
  }
  auto left_out = [&options](int k) {
    return std::find(options.guidance.left_out.begin(), options.guidance.left_out.end(), k) !=
           options.guidance.left_out.end();
  };
  std::shared_ptr<MissionPlan> computed;
  if (!whole_mission_invalid && static_cast<int>(options.guidance.left_out.size()) < n) {
    try {
      Progress part = progress;
      part.report = [&progress](double f, const std::string& stage) {
        if (progress.report) progress.report(0.95 * f, stage);
      };
      computed = std::make_shared<MissionPlan>(computeMissionPlan(mission, options, part));
    } catch (const Cancelled&) {
      throw;
    } catch (const std::exception& e) {
      out->errors.push_back(e.what());
    }
  }
  if (computed) {
    out->computation = computed;
    out->full_plan = computed->plan;
    for (int k = 0; k < n; ++k) {
      const PlannedRoute& p = computed->routes[k];
      RouteOutcome& o = out->routes[k];
      if (!p.error.empty()) {
        o.error = p.error;
        out->errors.push_back(p.error);
      }
      o.warnings = p.warnings;
      out->warnings.insert(out->warnings.end(), p.warnings.begin(), p.warnings.end());
      if (!p.computed() || p.end_stretch == 0 || !o.error.empty()) continue;
      o.plan = computed->plan;
      o.t0_s = p.t0_s;
      o.t1_s = p.t1_s;
      for (size_t i = p.first_stretch; i < p.end_stretch; ++i) {
        const RouteGuidance* g = &computed->plan->routes()[i];
        std::shared_ptr<const RouteSimulation> sim;
        if (!computed->simulation.empty())
          sim = std::shared_ptr<const RouteSimulation>(computed, &computed->simulation[i]);
        o.stretches.push_back({g, sim});
        if (g->route_index >= 0) o.ground.push_back(routeGround(*computed->plan, *g));
      }
      o.guidance = o.stretches.front().guidance;
      o.simulation = routeSimulation(o.stretches);
      o.sim_error = computed->simulation_error;
    }
    if (!computed->simulation_error.empty()) out->errors.push_back(computed->simulation_error);
  }

  progress(0.95, "ground track");
  double t0 = 1e300, t1 = -1e300;
  for (int k = 0; k < n; ++k) {
    const RouteOutcome& o = out->routes[k];
    if (left_out(k) || !std::isfinite(o.t0_s) || !std::isfinite(o.t1_s)) continue;
    t0 = std::min(t0, o.t0_s - kMargin_s);
    t1 = std::max(t1, o.t1_s + kMargin_s);
  }
  if (t0 > t1) {
    t0 = 0.0;
    t1 = kEmptySpan_s;
  }
  out->span_t0_s = std::max(0.0, t0);
  out->span_t1_s = std::max(out->span_t0_s + 1.0, t1);
  if (orbit_invalid) return out;  // the ground track needs a valid orbit, epoch and Earth
  try {
    out->environment =
        std::make_shared<GuidanceEnvironment>(mission, out->span_t0_s, out->span_t1_s);
    // An ephemeris file covers its own span only: the ground track and the map's searches stay in it.
    const Ephemeris& eph = out->environment->ephemeris();
    if (eph.validFrom_s() < out->span_t1_s && eph.validTo_s() > out->span_t0_s) {
      out->span_t0_s = std::max(out->span_t0_s, eph.validFrom_s());
      out->span_t1_s = std::min(out->span_t1_s, eph.validTo_s());
    }
    out->ground_track = groundTrack(*out->environment, out->span_t0_s, out->span_t1_s);
  } catch (const std::exception& e) {
    out->errors.push_back(std::string("ground track: ") + e.what());
  }
  progress(1.0, "done");
  return out;
}

}  // namespace vizir::ui
