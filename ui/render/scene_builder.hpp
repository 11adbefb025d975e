// Samples a mission's guidance results into SceneState frames (pure: no Qt 3D, testable).
// Inside a route the attitude is the guidance's (GuidancePlan::sample); between routes the
// camera looks at the nadir with +X along the ground velocity (no slew is modelled there).
#pragma once

#include <memory>

#include "core/guidance/guidance_environment.hpp"
#include "core/guidance/guidance_plan.hpp"
#include "core/mission/mission.hpp"
#include "ui/render/scene_state.hpp"

namespace vizir::render {

struct SceneOptions {
  int orbit_samples = 240;        ///< orbit and ground track polyline vertices
  double swath_step_s = 1.0;      ///< spacing of the swath samples
  int footprint_edge_samples = 8; ///< ground points along each long edge of a footprint
  double line_lift_m = 3000.0;    ///< ground lines drawn this high (the mesh is faceted)
};

class SceneBuilder {
 public:
  /// Prepares the orbit and Earth rotation for frames in [t0_s, t1_s].
  SceneBuilder(const Mission& mission, std::shared_ptr<const GuidancePlan> plan, double t0_s,
               double t1_s, SceneOptions options = {});

  SceneState at(double t_s) const;
  double orbitPeriod_s() const { return period_s_; }
  const GuidanceEnvironment& environment() const { return *env_; }

 private:
  const RouteGuidance* activeRoute(double t_s) const;
  void addFootprints(SceneState& s, const GuidanceSample& g, const RouteGuidance& r) const;
  void addSwath(SceneState& s, const RouteGuidance& r, double t_s) const;

  Mission mission_;
  std::shared_ptr<const GuidancePlan> plan_;
  std::unique_ptr<GuidanceEnvironment> env_;
  SceneOptions options_;
  double period_s_ = 5800.0;
  std::vector<GroundPolyline> routes_;
};

}  // namespace vizir::render
