#include "ui/view3d/scene_source.hpp"

namespace vizir::ui {

std::shared_ptr<const SceneSource> SceneSource::make(const ComputeResultPtr& result) {
  if (!result || !result->environment) return nullptr;
  auto source = std::make_shared<SceneSource>();
  source->result_ = result;
  std::vector<render::SceneStretch> stretches;
  // Every stretch of each route's plan (strips, legs, looks and the slews inside the route); the
  // closed loop belongs to the route's first stretch (what the worker simulates).
  for (const RouteOutcome& r : result->routes)
    if (r.plan && r.guidance)
      for (const RouteGuidance& g : r.plan->routes())
        stretches.push_back({r.plan, &g, &g == r.guidance ? r.simulation : nullptr});
  // The slews between the routes from the whole plan, as `vizir-cli render` shows them.
  auto covered = [&stretches](const RouteGuidance& g) {
    for (const render::SceneStretch& s : stretches)
      if (g.t0_s < s.guidance->t1_s - 1e-6 && g.t1_s > s.guidance->t0_s + 1e-6) return true;
    return false;
  };
  if (result->full_plan)
    for (const RouteGuidance& g : result->full_plan->routes())
      if (g.route_index < 0 && !covered(g)) stretches.push_back({result->full_plan, &g, nullptr});
  source->t0_s_ = result->span_t0_s;
  source->t1_s_ = result->span_t1_s;
  source->builder_ = std::make_unique<render::SceneBuilder>(result->mission, std::move(stretches),
                                                            source->t0_s_, source->t1_s_);
  return source;
}

SceneFrame SceneSource::frameAt(double t_s, render::SceneDrive drive,
                                const std::shared_ptr<const TelemetryReplay>& telemetry) const {
  SceneFrame f;
  f.t_s = t_s;
  f.main = builder_->at(t_s, drive);
  if (telemetry) f.telemetry = builder_->atTelemetry(telemetry->at(t_s));
  return f;
}

}  // namespace vizir::ui
