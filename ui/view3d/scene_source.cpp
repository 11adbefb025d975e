#include "ui/view3d/scene_source.hpp"

namespace vizir::ui {

std::shared_ptr<const SceneSource> SceneSource::make(const ComputeResultPtr& result) {
  if (!result || !result->environment) return nullptr;
  auto source = std::make_shared<SceneSource>();
  source->result_ = result;
  std::vector<render::SceneStretch> stretches;
  // Every stretch of the mission's one plan (routes' legs, strips and looks, the slews inside
  // and between routes) with its part of the one closed loop, as `vizir-cli render` shows them.
  if (const auto& c = result->computation; c && c->plan)
    for (size_t i = 0; i < c->plan->routes().size(); ++i)
      stretches.push_back({c->plan, &c->plan->routes()[i],
                           c->simulation.empty() ? nullptr
                                                 : std::shared_ptr<const RouteSimulation>(c, &c->simulation[i])});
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
