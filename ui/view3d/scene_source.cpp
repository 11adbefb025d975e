#include "ui/view3d/scene_source.hpp"

namespace vizir::ui {

std::shared_ptr<const SceneSource> SceneSource::make(const ComputeResultPtr& result) {
  if (!result || !result->environment) return nullptr;
  auto source = std::make_shared<SceneSource>();
  source->result_ = result;
  std::vector<render::SceneStretch> stretches;
  for (const RouteOutcome& r : result->routes)
    if (r.plan && r.guidance) stretches.push_back({r.plan, r.guidance, r.simulation});
  if (result->full_plan)  // the slews between the routes, as `vizir-cli render` shows them
    for (const RouteGuidance& g : result->full_plan->routes())
      if (g.route_index < 0) stretches.push_back({result->full_plan, &g, nullptr});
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
