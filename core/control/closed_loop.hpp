// Closed-loop attitude simulation (seed 000 §3 and §4): the true rigid body with wheels
// (eq 6, RK4 at simulation.step_s), the PD Lyapunov controller (eq 7) sampled every
// controller.period_s with a zero-order hold, the actuators (wheels or an ideal torquer with
// limits and dead band) and the disturbances of §3.2.
//
// Which inertia is the truth: spacecraft.inertia_kg_m2 is the TRUE inertia (the plant and the
// gravity-gradient disturbance use it); the controller uses J_ctrl = inertia_kg_m2 -
// disturbances.inertia_error_kg_m2, and its gains are derived from J_ctrl. The controller knows
// the state exactly (no sensor model).
#pragma once

#include <functional>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/control/pd_lyapunov_controller.hpp"
#include "core/control/reference_attitude.hpp"
#include "core/disturbance/disturbance_model.hpp"
#include "core/disturbance/orbit_environment.hpp"
#include "core/dynamics/attitude_state.hpp"
#include "core/dynamics/ideal_torquer.hpp"
#include "core/dynamics/reaction_wheels.hpp"
#include "core/dynamics/rigid_body.hpp"
#include "core/mission/mission.hpp"
#include "core/util/progress.hpp"

namespace vizir {

/// What the loop knows at one control instant t_k, for per-interval figures: the errors at t_k,
/// and whether the period [t_k, t_k + duration_s] saturated (duration 0 at the final instant).
struct ControlInstant {
  double t_s = 0.0;
  double duration_s = 0.0;
  double attitude_error_rad = 0.0;
  double rate_error_rad_s = 0.0;
  bool saturated = false;
};

struct ClosedLoopOptions {
  /// Initial error: the body is the reference turned by this rotation vector (deg; see
  /// AttitudeError), and its rate is A omega_ref + this (deg/s, body axes). Unset: taken from
  /// SimulationSpec.
  std::optional<Eigen::Vector3d> initial_attitude_error_deg;
  std::optional<Eigen::Vector3d> initial_rate_error_deg_s;
  /// Output every this many seconds (a multiple of controller.period_s); unset: every period.
  std::optional<double> output_step_s;
  /// The controller's M_ext_est (000 eq 7): gravity gradient with J_ctrl. Unset: on exactly
  /// when the gravity-gradient disturbance is simulated (disturbances.gravity_gradient).
  std::optional<bool> gravity_gradient_estimate;
  double wheel_friction_1_s = 0.0;        ///< viscous friction of every wheel (1/s)
  double atmosphere_density_scale = 1.0;  ///< multiplies the model density (Monte Carlo)
  /// Reported every 1% of the periods (stage "closed loop"); its cancel flag is looked at every
  /// control period, and run() throws Cancelled when it is set.
  Progress progress;
  std::function<void(const ControlInstant&)> on_control_instant;  ///< every control instant
};

struct ClosedLoopSample {
  double t_s = 0.0;
  Eigen::Quaterniond q_body_from_eci = Eigen::Quaterniond::Identity();  ///< actual
  Eigen::Vector3d w_body_eci_rad_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d eps_body_eci_rad_s2 = Eigen::Vector3d::Zero();  ///< actual omega'
  Eigen::Vector3d torque_commanded_N_m = Eigen::Vector3d::Zero();  ///< controller output
  Eigen::Vector3d torque_applied_N_m = Eigen::Vector3d::Zero();    ///< by the actuators on the body
  DisturbanceTorques disturbance;                                  ///< per kind; .total_N_m()
  Eigen::Vector3d disturbance_total_N_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d disturbance_estimate_N_m = Eigen::Vector3d::Zero();  ///< the controller's
  WheelVector wheel_momentum_N_m_s;                                 ///< per wheel (empty: torquer)
  Eigen::Vector3d wheel_momentum_body_N_m_s = Eigen::Vector3d::Zero();
  double attitude_error_rad = 0.0;
  Eigen::Vector3d error_rotation_vector_rad = Eigen::Vector3d::Zero();
  Eigen::Vector3d rate_error_body_rad_s = Eigen::Vector3d::Zero();  ///< omega - A omega_ref
  double rate_error_rad_s = 0.0;                                    ///< its norm
  double lyapunov_J = 0.0;  ///< 000 §3.1 V with the controller's inertia
  bool saturated = false;   ///< torque limit or momentum limit during the following period
};

struct ClosedLoopSummary {
  double max_attitude_error_rad = 0.0;  ///< over all control instants
  double max_rate_error_rad_s = 0.0;
  double saturated_fraction = 0.0;      ///< share of control periods with saturation
  long control_periods = 0;
  long integration_steps = 0;
};

struct ClosedLoopResult {
  std::vector<ClosedLoopSample> samples;
  ClosedLoopSummary summary;
};

class ClosedLoop {
 public:
  /// Throws InputError: step_s <= 0, period_s <= 0, step_s > period_s, period_s not an integer
  /// multiple of step_s (within 1e-9), bad inertia, bad wheels, unknown controller kind, gains
  /// unstable with the period (sampled_stability.hpp).
  ClosedLoop(const SpacecraftSpec& spacecraft, const ControllerSpec& controller,
             const DisturbancesSpec& disturbances, const SimulationSpec& simulation,
             ReferenceAttitudeFn reference, OrbitEnvironmentFn environment,
             const ClosedLoopOptions& options = {});

  /// Simulates [t0_s, t1_s]; samples at t0 + k output_step and at t1. Throws Cancelled when the
  /// options' progress is cancelled.
  ClosedLoopResult run(double t0_s, double t1_s) const;

  const Eigen::Matrix3d& inertia_truth_kg_m2() const { return body_.inertia_kg_m2(); }
  const PdLyapunovController& controller() const { return controller_; }
  const DisturbanceModel& disturbances() const { return disturbances_; }
  const std::optional<ReactionWheelArray>& wheels() const { return wheels_; }
  double step_s() const { return step_s_; }
  double period_s() const { return period_s_; }

 private:
  RigidBody body_;
  PdLyapunovController controller_;
  DisturbanceModel disturbances_;
  std::optional<ReactionWheelArray> wheels_;
  IdealTorquer torquer_;
  SimulationSpec simulation_;
  ClosedLoopOptions options_;
  ReferenceAttitudeFn reference_;
  OrbitEnvironmentFn environment_;
  double step_s_;
  double period_s_;
  int steps_per_period_;
};

}  // namespace vizir
