// The 3D view's data: the SceneBuilder of one computation (every route's guidance stretch with
// its closed-loop simulation, and the slews of the whole plan between them: ComputeResult) and, when a telemetry file is loaded, its replay.
// frameAt() samples both at one time into the SceneStates a frame shows; it only reads immutable
// results, so it runs on a worker thread (the view never computes on the GUI thread).
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "core/telemetry/replay.hpp"
#include "ui/render/scene_builder.hpp"
#include "ui/worker/guidance_worker.hpp"

namespace vizir::ui {

class SceneSource;

struct SceneFrame {
  double t_s = 0.0;
  render::SceneState main;  ///< guidance or closed loop (the drive asked for)
  std::optional<render::SceneState> telemetry;  ///< the telemetry-driven scene, when asked for
  std::shared_ptr<const SceneSource> source;  ///< what sampled it (null: nothing to show)
  std::string error;  ///< why nothing could be sampled
};

class SceneSource {
 public:
  /// Null when the result has no environment (invalid orbit).
  static std::shared_ptr<const SceneSource> make(const ComputeResultPtr& result);

  SceneFrame frameAt(double t_s, render::SceneDrive drive,
                     const std::shared_ptr<const TelemetryReplay>& telemetry) const;
  const render::SceneBuilder& builder() const { return *builder_; }
  double t0_s() const { return t0_s_; }
  double t1_s() const { return t1_s_; }

 private:
  ComputeResultPtr result_;  ///< keeps the plans and simulations the builder points into alive
  std::unique_ptr<render::SceneBuilder> builder_;
  double t0_s_ = 0.0, t1_s_ = 0.0;
};

}  // namespace vizir::ui
