#include "core/control/closed_loop.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/control/sampled_stability.hpp"
#include "core/dynamics/eigen_spec.hpp"
#include "core/dynamics/rk4.hpp"
#include "core/math/angles.hpp"
#include "core/math/quaternion_kinematics.hpp"
#include "core/mission/sampling_rule.hpp"
#include "core/util/errors.hpp"

namespace vizir {
namespace {

Eigen::Matrix3d controllerInertia(const SpacecraftSpec& sc, const DisturbancesSpec& d) {
  const Eigen::Matrix3d j = toEigen(sc.inertia_kg_m2) - toEigen(d.inertia_error_kg_m2);
  validateInertia(j, "spacecraft.inertia_kg_m2 - disturbances.inertia_error_kg_m2");
  return j;
}

Eigen::Matrix3d truthInertia(const SpacecraftSpec& sc) {
  const Eigen::Matrix3d j = toEigen(sc.inertia_kg_m2);
  validateInertia(j, "spacecraft.inertia_kg_m2");
  return j;
}

int checkedStepsPerPeriod(double step_s, double period_s) {
  if (const auto problem = samplingProblem(step_s, period_s))
    throw InputError(problem->pointer + ": " + problem->text);
  return stepsPerPeriod(step_s, period_s);
}

std::optional<ReactionWheelArray> makeWheels(const SpacecraftSpec& sc, double friction) {
  if (!sc.wheels) return std::nullopt;
  ReactionWheelConfig c;
  for (const Vec3d& a : sc.wheels->axes_body) c.axes_body.push_back(toEigen(a));
  if (c.axes_body.empty()) c.axes_body = orthogonalWheelAxes();
  c.max_torque_N_m = sc.wheels->max_torque_N_m;
  c.max_momentum_N_m_s = sc.wheels->max_momentum_N_m_s;
  c.min_torque_N_m = sc.min_torque_N_m;
  c.friction_1_s = friction;
  return ReactionWheelArray(c);
}

}  // namespace

ClosedLoop::ClosedLoop(const SpacecraftSpec& spacecraft, const ControllerSpec& controller,
                       const DisturbancesSpec& disturbances, const SimulationSpec& simulation,
                       ReferenceAttitudeFn reference, OrbitEnvironmentFn environment,
                       const ClosedLoopOptions& options)
    : body_(truthInertia(spacecraft)),
      controller_(controllerInertia(spacecraft, disturbances),
                  controllerGains(controller, controllerInertia(spacecraft, disturbances)),
                  options.gravity_gradient_estimate.value_or(disturbances.gravity_gradient)),
      disturbances_(DisturbanceModel::fromSpec(spacecraft, disturbances, options.atmosphere_density_scale)),
      wheels_(makeWheels(spacecraft, options.wheel_friction_1_s)),
      torquer_{spacecraft.max_torque_N_m, spacecraft.min_torque_N_m},
      simulation_(simulation),
      options_(options),
      reference_(std::move(reference)),
      environment_(std::move(environment)),
      step_s_(simulation.step_s),
      period_s_(controller.period_s),
      steps_per_period_(checkedStepsPerPeriod(simulation.step_s, controller.period_s)) {
  if (const auto problem = controllerKindProblem(controller.kind))
    throw InputError("/controller/kind: " + *problem);
  if (!wheels_ && !(spacecraft.max_torque_N_m > 0.0))
    throw InputError("spacecraft.max_torque_N_m must be positive");
  if (!(spacecraft.min_torque_N_m >= 0.0))
    throw InputError("spacecraft.min_torque_N_m must be non-negative");
  if (!reference_ || !environment_) throw InputError("ClosedLoop: missing reference or environment");
  checkSampledLoopStable(body_.inertia_kg_m2(), controller_.gains(), period_s_);
  if (options_.output_step_s) {
    const double r = *options_.output_step_s / period_s_;
    if (!(r >= 1.0 - 1e-9) || std::abs(*options_.output_step_s - std::round(r) * period_s_) > 1e-9)
      throw InputError("output step must be a positive multiple of controller.period_s");
  }
}

namespace {

// The actuator model: the command held over one control period (zero-order hold) and the torque
// it applies to the body: the wheels' momentum rate within their limits, or the ideal torquer.
class HeldActuators {
 public:
  HeldActuators(const std::optional<ReactionWheelArray>& wheels, const IdealTorquer& torquer)
      : wheels_(wheels), torquer_(torquer), motor_(WheelVector::Zero(count())) {}

  int count() const { return wheels_ ? wheels_->count() : 0; }

  /// Holds the controller's torque for the coming period; true when the command saturates.
  bool hold(const Eigen::Vector3d& torque_body_N_m) {
    bool saturated = false;
    if (wheels_) {
      const WheelCommand wc = wheels_->distribute(torque_body_N_m);
      motor_ = wc.motor_torque_N_m;
      saturated = wc.saturated;
    } else {
      torquer_torque_ = torquer_.apply(torque_body_N_m, &saturated);
    }
    return saturated;
  }

  /// Torque on the body in state s under the held command (h_rate: the wheels' momentum rate).
  Eigen::Vector3d appliedTorque(const AttitudeState& s, WheelVector* h_rate) {
    if (wheels_) {
      *h_rate = wheels_->momentumRate(motor_, s.h_wheels_N_m_s, &momentum_limited_);
      return wheels_->bodyTorque(*h_rate);
    }
    return torquer_torque_;
  }

  Eigen::Vector3d bodyMomentum(const AttitudeState& s) const {
    return wheels_ ? wheels_->bodyMomentum(s.h_wheels_N_m_s) : Eigen::Vector3d::Zero();
  }

  /// A wheel that reached its momentum limit inside the step stops there: remove the overshoot
  /// from the wheel and the matching reaction from the body, so that the total momentum
  /// K = J omega + W h is unchanged by the correction.
  void stopAtMomentumLimit(AttitudeState& x, const RigidBody& body) const {
    if (!wheels_) return;
    const double hmax = wheels_->config().max_momentum_N_m_s;
    const WheelVector clamped = x.h_wheels_N_m_s.cwiseMax(-hmax).cwiseMin(hmax);
    const WheelVector excess = x.h_wheels_N_m_s - clamped;
    if (excess.cwiseAbs().maxCoeff() > 0.0) {
      x.w_body_eci_rad_s += body.inertia_inverse() * wheels_->bodyMomentum(excess);
      x.h_wheels_N_m_s = clamped;
    }
  }

  void clearMomentumLimit() { momentum_limited_ = false; }
  bool momentumLimited() const { return momentum_limited_; }

 private:
  const std::optional<ReactionWheelArray>& wheels_;
  const IdealTorquer& torquer_;
  WheelVector motor_;
  Eigen::Vector3d torquer_torque_ = Eigen::Vector3d::Zero();
  bool momentum_limited_ = false;
};

// The step: the plant (000 eq 6, RK4) over one control period under the held command, the
// environment prepared at each step's start, middle and end (the RK4 stage times).
class PeriodStepper {
 public:
  PeriodStepper(const RigidBody& body, const DisturbanceModel& disturbances,
                const OrbitEnvironmentFn& environment, HeldActuators& actuators, double t0_s)
      : body_(body), disturbances_(disturbances), environment_(environment), act_(actuators),
        orbit_now_(environment(t0_s)), env_now_(disturbances.prepare(orbit_now_)) {}

  /// The state at t_end from x at t_start in n_sub equal steps; returns the steps taken.
  long integrate(AttitudeState& x, double t_start, double t_end, long n_sub) {
    const double h = (t_end - t_start) / static_cast<double>(n_sub);
    for (long i = 0; i < n_sub; ++i) {
      const double ts = t_start + static_cast<double>(i) * h;
      const double te = (i + 1 == n_sub) ? t_end : t_start + static_cast<double>(i + 1) * h;
      ta_ = ts;
      tm_ = ts + 0.5 * (te - ts);
      env_a_ = env_now_;
      env_m_ = disturbances_.prepare(environment_(tm_));
      orbit_now_ = environment_(te);
      env_b_ = disturbances_.prepare(orbit_now_);
      x = rk4Step(x, ts, te - ts, [this](double t, const AttitudeState& s) { return derivative(t, s); });
      act_.stopAtMomentumLimit(x, body_);
      env_now_ = env_b_;
    }
    return n_sub;
  }

  const OrbitEnvironment& orbitNow() const { return orbit_now_; }
  const DisturbanceEnvironment& environmentNow() const { return env_now_; }

 private:
  const DisturbanceEnvironment& environmentAt(double t) const {
    if (t == ta_) return env_a_;
    if (t == tm_) return env_m_;
    return env_b_;
  }

  AttitudeRate derivative(double t, const AttitudeState& s) {
    AttitudeRate d;
    const Eigen::Quaterniond q = s.quaternion();
    const DisturbanceTorques dist = disturbances_.evaluate(q.toRotationMatrix(), environmentAt(t));
    WheelVector h_rate(act_.count());
    const Eigen::Vector3d m_ctrl = act_.appliedTorque(s, &h_rate);
    d.w_body_eci_rad_s =
        body_.angularAcceleration(s.w_body_eci_rad_s, act_.bodyMomentum(s), dist.total_N_m() + m_ctrl);
    d.q_body_from_eci_wxyz = quatRateFromAngularVelocity(s.q_body_from_eci_wxyz, s.w_body_eci_rad_s);
    d.h_wheels_N_m_s = act_.count() > 0 ? h_rate : WheelVector(0);
    return d;
  }

  const RigidBody& body_;
  const DisturbanceModel& disturbances_;
  const OrbitEnvironmentFn& environment_;
  HeldActuators& act_;
  OrbitEnvironment orbit_now_;
  DisturbanceEnvironment env_now_;
  DisturbanceEnvironment env_a_, env_m_, env_b_;
  double ta_ = 0.0, tm_ = 0.0;
};

// The bookkeeping of one control instant: the published sample (state, torques, errors).
ClosedLoopSample recordSample(double t, const AttitudeState& x, const ControlOutput& u,
                              const Eigen::Vector3d& hb, const DisturbanceModel& disturbances,
                              const DisturbanceEnvironment& env_now, HeldActuators& act,
                              const RigidBody& body) {
  ClosedLoopSample sample;
  const Eigen::Quaterniond q = x.quaternion();
  sample.t_s = t;
  sample.q_body_from_eci = q;
  sample.w_body_eci_rad_s = x.w_body_eci_rad_s;
  sample.torque_commanded_N_m = u.torque_body_N_m;
  sample.disturbance = disturbances.evaluate(q.toRotationMatrix(), env_now);
  sample.disturbance_total_N_m = sample.disturbance.total_N_m();
  sample.disturbance_estimate_N_m = u.disturbance_estimate_N_m;
  sample.wheel_momentum_N_m_s = x.h_wheels_N_m_s;
  sample.wheel_momentum_body_N_m_s = hb;
  sample.attitude_error_rad = u.error.angle_rad;
  sample.error_rotation_vector_rad = u.error.rotation_vector_rad;
  sample.rate_error_body_rad_s = u.error.w_rel_body_rad_s;
  sample.rate_error_rad_s = u.error.w_rel_body_rad_s.norm();
  sample.lyapunov_J = u.lyapunov_J;
  WheelVector h_rate(act.count());
  sample.torque_applied_N_m = act.appliedTorque(x, &h_rate);  // the momentum limit is cleared before the period
  sample.eps_body_eci_rad_s2 =
      body.angularAcceleration(x.w_body_eci_rad_s, hb, sample.disturbance_total_N_m + sample.torque_applied_N_m);
  return sample;
}

// Progress in hundredths, and at the end.
class ProgressReport {
 public:
  explicit ProgressReport(const Progress& progress) : progress_(progress) {}
  void periodDone(long k, long n_periods) {
    if (!progress_.report) return;
    const double f = static_cast<double>(k + 1) / static_cast<double>(n_periods);
    if (f - last_ >= 0.01 || k + 1 == n_periods) {
      progress_.report(f, "closed loop");
      last_ = f;
    }
  }

 private:
  const Progress& progress_;
  double last_ = -1.0;
};

}  // namespace

ClosedLoopResult ClosedLoop::run(double t0_s, double t1_s) const {
  if (!(t1_s > t0_s)) throw InputError("ClosedLoop::run: t1 must be after t0");
  ClosedLoopResult result;
  const long n_periods = static_cast<long>(std::ceil((t1_s - t0_s) / period_s_ - 1e-9));
  const long out_every =
      options_.output_step_s ? std::lround(*options_.output_step_s / period_s_) : 1L;
  result.samples.reserve(static_cast<size_t>(n_periods / out_every + 2));

  // Initial state: q_body = exp(-alpha) (x) q_ref, omega = A omega_ref + d omega.
  const ReferenceAttitude ref0 = reference_(t0_s);
  const Eigen::Vector3d alpha0 =
      options_.initial_attitude_error_deg.value_or(toEigen(simulation_.initial_attitude_error_deg)) * kDegToRad;
  const Eigen::Vector3d dw0 =
      options_.initial_rate_error_deg_s.value_or(toEigen(simulation_.initial_rate_error_deg_s)) * kDegToRad;
  const double a0 = alpha0.norm();
  const Eigen::Quaterniond q_err =
      a0 > 0.0 ? Eigen::Quaterniond(Eigen::AngleAxisd(-a0, alpha0 / a0)) : Eigen::Quaterniond::Identity();
  AttitudeState x;
  x.setQuaternion((q_err * ref0.q_body_from_eci).normalized());
  x.w_body_eci_rad_s = q_err.toRotationMatrix() * ref0.w_body_eci_rad_s + dw0;
  HeldActuators act(wheels_, torquer_);
  x.h_wheels_N_m_s = WheelVector::Zero(act.count());

  PeriodStepper stepper(body_, disturbances_, environment_, act, t0_s);
  ProgressReport progress(options_.progress);
  double t = t0_s;
  long saturated_periods = 0;
  ClosedLoopSummary& sum = result.summary;

  for (long k = 0; k <= n_periods; ++k) {
    const bool last = (k == n_periods);
    if (!last) options_.progress.throwIfCancelled();
    // Control at t_k (zero-order hold until t_{k+1}).
    const ReferenceAttitude ref = reference_(t);
    const Eigen::Vector3d hb = act.bodyMomentum(x);
    const ControlOutput u =
        controller_.compute(x.quaternion(), x.w_body_eci_rad_s, hb, ref, stepper.orbitNow().r_eci_m);
    bool saturated = act.hold(u.torque_body_N_m);
    sum.max_attitude_error_rad = std::max(sum.max_attitude_error_rad, u.error.angle_rad);
    sum.max_rate_error_rad_s = std::max(sum.max_rate_error_rad_s, u.error.w_rel_body_rad_s.norm());

    const bool record = last || (k % out_every == 0);
    ClosedLoopSample sample;
    if (record)
      sample = recordSample(t, x, u, hb, disturbances_, stepper.environmentNow(), act, body_);
    if (last) {
      if (options_.on_control_instant)
        options_.on_control_instant({t, 0.0, u.error.angle_rad, u.error.w_rel_body_rad_s.norm(), saturated});
      sample.saturated = saturated;
      result.samples.push_back(std::move(sample));
      break;
    }

    // Integrate the period [t_k, t_{k+1}] (the last one may be short).
    const double t_start = t0_s + static_cast<double>(k) * period_s_;
    const double t_end = std::min(t0_s + static_cast<double>(k + 1) * period_s_, t1_s);
    long n_sub = steps_per_period_;
    if (k + 1 == n_periods) n_sub = std::max(1L, static_cast<long>(std::ceil((t_end - t_start) / step_s_ - 1e-9)));
    act.clearMomentumLimit();
    sum.integration_steps += stepper.integrate(x, t_start, t_end, n_sub);
    t = t_end;
    saturated = saturated || act.momentumLimited();
    if (saturated) ++saturated_periods;
    if (options_.on_control_instant)
      options_.on_control_instant({t_start, t_end - t_start, u.error.angle_rad, u.error.w_rel_body_rad_s.norm(), saturated});
    ++sum.control_periods;
    if (record) {
      sample.saturated = saturated;
      result.samples.push_back(std::move(sample));
    }
    progress.periodDone(k, n_periods);
  }
  sum.saturated_fraction =
      sum.control_periods > 0 ? static_cast<double>(saturated_periods) / static_cast<double>(sum.control_periods) : 0.0;
  return result;
}

}  // namespace vizir
