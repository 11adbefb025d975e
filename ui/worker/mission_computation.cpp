#include "ui/worker/mission_computation.hpp"

#include <algorithm>
#include <cmath>

#include "core/mission/mission_json.hpp"
#include "core/util/errors.hpp"

namespace vizir::ui {
namespace {

constexpr double kMargin_s = 300.0;           // ground track shown before/after the routes
constexpr double kEmptySpan_s = 6000.0;       // about one orbit when there is no route
constexpr double kDefaultTrackDuration_s = 60.0;  // as core/guidance/guidance_plan.cpp

// Rows every kSimOutputStep_s rounded to a multiple of the control period (the closed loop's rule).
SimulationOptions simulationOptions(const Mission& mission) {
  const double period = mission.controller.period_s;
  SimulationOptions o;
  o.output_step_s = period * std::max(1.0, std::round(kSimOutputStep_s / period));
  return o;
}

}  // namespace

int ComputeResult::routeAt(double t_s) const {
  for (size_t k = 0; k < routes.size(); ++k)
    if (routes[k].guidance && t_s >= routes[k].t0_s && t_s <= routes[k].t1_s)
      return static_cast<int>(k);
  return -1;
}

std::shared_ptr<const ComputeResult> computeMission(const Mission& mission,
                                                    const Progress& progress) {
  auto out = std::make_shared<ComputeResult>();
  out->mission = mission;
  progress(0.0, "validation");
  out->errors = validateMission(mission, "mission");
  if (!out->errors.empty()) return out;

  const int n = static_cast<int>(mission.routes.size());
  out->routes.resize(n);
  for (int k = 0; k < n; ++k) {
    const RouteSpec& spec = mission.routes[k];
    RouteOutcome& o = out->routes[k];
    o.t0_s = spec.start_s;
    o.t1_s = spec.start_s + spec.duration_s.value_or(kDefaultTrackDuration_s);
    // Route k's share of the progress: guidance in the first half, simulation in the second.
    auto share = [&progress, k, n](double from) {
      Progress part = progress;
      part.report = [&progress, k, n, from](double f, const std::string& stage) {
        if (progress.report) progress.report((k + from + 0.45 * f) / (n + 1.0), stage);
      };
      return part;
    };
    try {
      GuidanceOptions opt;
      opt.only_route = k;
      o.plan = GuidancePlan::compute(mission, opt, share(0.0));
      o.guidance = &o.plan->routes().front();
      o.t0_s = o.guidance->t0_s;
      o.t1_s = o.guidance->t1_s;
      o.ground = routeGround(*o.plan, *o.guidance);
    } catch (const Cancelled&) {
      throw;
    } catch (const std::exception& e) {
      o.error = e.what();
      out->errors.push_back(o.error);
      continue;
    }
    try {
      o.simulation = std::make_shared<const RouteSimulation>(
          simulateRoute(mission, *o.plan, *o.guidance, simulationOptions(mission), share(0.45)));
    } catch (const Cancelled&) {
      throw;
    } catch (const std::exception& e) {
      o.sim_error = "simulation: " + std::string(e.what());
      out->errors.push_back(o.sim_error);
    }
  }

  // The slews joining the routes, as the CLI plans them (the views show them between routes).
  const bool all_routes = std::all_of(out->routes.begin(), out->routes.end(),
                                      [](const RouteOutcome& o) { return o.plan != nullptr; });
  if (n > 1 && all_routes) {
    try {
      Progress part;  // cancellable like the rest; reported in the last route's share
      part.cancel = progress.cancel;
      part.report = [&progress, n](double f, const std::string& stage) {
        if (progress.report) progress.report((n - 0.1 + 0.1 * f) / (n + 1.0), "slews: " + stage);
      };
      out->full_plan = GuidancePlan::compute(mission, {}, part);
    } catch (const Cancelled&) {
      throw;
    } catch (const std::exception& e) {
      out->errors.push_back(std::string("slews between the routes: ") + e.what());
    }
  }
  progress(double(n) / (n + 1.0), "ground track");
  double t0 = n ? 1e300 : 0.0, t1 = n ? -1e300 : kEmptySpan_s;
  for (const RouteOutcome& o : out->routes) {
    t0 = std::min(t0, o.t0_s - kMargin_s);
    t1 = std::max(t1, o.t1_s + kMargin_s);
  }
  out->span_t0_s = std::max(0.0, t0);
  out->span_t1_s = std::max(out->span_t0_s + 1.0, t1);
  try {
    out->environment =
        std::make_shared<GuidanceEnvironment>(mission, out->span_t0_s, out->span_t1_s);
    out->ground_track = groundTrack(*out->environment, out->span_t0_s, out->span_t1_s);
  } catch (const std::exception& e) {
    out->errors.push_back(std::string("ground track: ") + e.what());
  }
  progress(1.0, "done");
  return out;
}

}  // namespace vizir::ui
