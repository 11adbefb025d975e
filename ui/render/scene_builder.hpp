// Samples a mission's results into SceneState frames (pure: no Qt 3D, testable). What drives the
// satellite is chosen per frame:
//  - Guidance: inside a stretch (route or slew) the guidance's attitude (GuidancePlan::sample);
//  - Simulation: the closed-loop attitude of the stretch's RouteSimulation (rows interpolated,
//    slerp), its swath coloured by the simulated smear; the guidance where no simulation exists;
//  - Telemetry (atTelemetry): a replayed sample's position and attitude (through the camera
//    mount), footprints and line of sight from them; where a block is absent or in a gap the
//    satellite keeps the plan's position and the nadir attitude, and the overlay says so.
// Outside every stretch the camera looks at the nadir with +X along the ground velocity.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "core/guidance/guidance_environment.hpp"
#include "core/guidance/guidance_plan.hpp"
#include "core/mission/mission.hpp"
#include "core/simulation/route_simulation.hpp"
#include "core/telemetry/replay.hpp"
#include "ui/render/scene_state.hpp"

namespace vizir::render {

struct SceneOptions {
  int orbit_samples = 240;        ///< orbit and ground track polyline vertices
  double swath_step_s = 1.0;      ///< spacing of the swath samples
  int footprint_edge_samples = 8; ///< ground points along each long edge of a footprint
  double line_lift_m = 3000.0;    ///< ground lines drawn this high (the mesh is faceted)
};

/// One stretch of guidance with the plan that owns it and, when computed, its closed loop.
struct SceneStretch {
  std::shared_ptr<const GuidancePlan> plan;
  const RouteGuidance* guidance = nullptr;  ///< inside plan
  std::shared_ptr<const RouteSimulation> simulation;  ///< null: not simulated
};

enum class SceneDrive { Guidance, Simulation };

class SceneBuilder {
 public:
  /// Every stretch of one plan (no simulation); frames prepared for [t0_s, t1_s].
  SceneBuilder(const Mission& mission, std::shared_ptr<const GuidancePlan> plan, double t0_s,
               double t1_s, SceneOptions options = {});
  /// Stretches of several plans (the GUI computes one plan a route), in any order.
  SceneBuilder(const Mission& mission, std::vector<SceneStretch> stretches, double t0_s,
               double t1_s, SceneOptions options = {});

  SceneState at(double t_s, SceneDrive drive = SceneDrive::Guidance) const;
  /// The scene driven by a replayed telemetry sample (at tm.t_s).
  SceneState atTelemetry(const ReplaySample& tm) const;

  double orbitPeriod_s() const { return period_s_; }
  const GuidanceEnvironment& environment() const { return *env_; }

 private:
  const SceneStretch* activeStretch(double t_s) const;
  /// Earth, Sun, orbit, ground track, routes, time line; sc = environment().at(t_s).
  SceneState base(double t_s, const SpacecraftSample& sc) const;
  void addCamera(SceneState& s, const GuidanceSample& g, int reference_array, double height_m) const;
  void addGuidanceSwath(SceneState& s, const SceneStretch& st, double t_s) const;
  void addSimulatedSwath(SceneState& s, const RouteSimulation& sim, int reference_array,
                         double height_m, double t_s) const;
  void addBoresight(SceneState& s, const Eigen::Matrix3d& R_ecef_from_eci,
                    const Eigen::Vector3d& r_ecef_m) const;

  Mission mission_;
  std::vector<SceneStretch> stretches_;
  std::unique_ptr<GuidanceEnvironment> env_;
  SceneOptions options_;
  double period_s_ = 5800.0;
  Eigen::Quaterniond q_cam_from_body_ = Eigen::Quaterniond::Identity();
  std::vector<GroundPolyline> routes_;
};

/// The closed-loop sample at t (rows interpolated: positions linearly, attitudes by slerp), or
/// nullopt outside the rows.
std::optional<GuidanceSample> simulatedSampleAt(const RouteSimulation& sim, double t_s);

}  // namespace vizir::render
