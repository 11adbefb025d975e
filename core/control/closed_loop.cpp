#include "core/control/closed_loop.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/control/sampled_stability.hpp"
#include "core/dynamics/eigen_spec.hpp"
#include "core/dynamics/rk4.hpp"
#include "core/math/quaternion_kinematics.hpp"
#include "core/util/errors.hpp"

namespace vizir {
namespace {

constexpr double kDeg = M_PI / 180.0;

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
  if (!(step_s > 0.0) || !std::isfinite(step_s)) throw InputError("simulation.step_s must be positive");
  if (!(period_s > 0.0) || !std::isfinite(period_s))
    throw InputError("controller.period_s must be positive");
  const double ratio = period_s / step_s;
  if (ratio < 1.0 - 1e-9)
    throw InputError("simulation.step_s (" + std::to_string(step_s) +
                     ") must not exceed controller.period_s (" + std::to_string(period_s) + ")");
  const double n = std::round(ratio);
  if (std::abs(period_s - n * step_s) > 1e-9)
    throw InputError("controller.period_s must be an integer multiple of simulation.step_s");
  return static_cast<int>(n);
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
  if (controller.kind != "pd_lyapunov")
    throw InputError("controller.kind: unknown controller '" + controller.kind + "'");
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
      options_.initial_attitude_error_deg.value_or(toEigen(simulation_.initial_attitude_error_deg)) * kDeg;
  const Eigen::Vector3d dw0 =
      options_.initial_rate_error_deg_s.value_or(toEigen(simulation_.initial_rate_error_deg_s)) * kDeg;
  const double a0 = alpha0.norm();
  const Eigen::Quaterniond q_err =
      a0 > 0.0 ? Eigen::Quaterniond(Eigen::AngleAxisd(-a0, alpha0 / a0)) : Eigen::Quaterniond::Identity();
  AttitudeState x;
  x.setQuaternion((q_err * ref0.q_body_from_eci).normalized());
  x.w_body_eci_rad_s = q_err.toRotationMatrix() * ref0.w_body_eci_rad_s + dw0;
  const int n_wheels = wheels_ ? wheels_->count() : 0;
  x.h_wheels_N_m_s = WheelVector::Zero(n_wheels);

  // Held actuator command over one period.
  WheelVector motor = WheelVector::Zero(n_wheels);
  Eigen::Vector3d torquer_torque = Eigen::Vector3d::Zero();
  bool momentum_limited = false;

  auto applied_torque = [&](const AttitudeState& s, WheelVector* h_rate) -> Eigen::Vector3d {
    if (wheels_) {
      *h_rate = wheels_->momentumRate(motor, s.h_wheels_N_m_s, &momentum_limited);
      return wheels_->bodyTorque(*h_rate);
    }
    return torquer_torque;
  };
  auto h_body = [&](const AttitudeState& s) -> Eigen::Vector3d {
    return wheels_ ? wheels_->bodyMomentum(s.h_wheels_N_m_s) : Eigen::Vector3d::Zero();
  };

  // Environment cache for the three RK4 stage times.
  DisturbanceEnvironment env_a, env_m, env_b;
  double ta = 0.0, tm = 0.0;
  auto env_at = [&](double t) -> const DisturbanceEnvironment& {
    if (t == ta) return env_a;
    if (t == tm) return env_m;
    return env_b;
  };
  auto deriv = [&](double t, const AttitudeState& s) -> AttitudeRate {
    AttitudeRate d;
    const Eigen::Quaterniond q = s.quaternion();
    const DisturbanceTorques dist = disturbances_.evaluate(q.toRotationMatrix(), env_at(t));
    WheelVector h_rate(n_wheels);
    const Eigen::Vector3d m_ctrl = applied_torque(s, &h_rate);
    d.w_body_eci_rad_s = body_.angularAcceleration(s.w_body_eci_rad_s, h_body(s), dist.total_N_m() + m_ctrl);
    d.q_body_from_eci_wxyz = quatRateFromAngularVelocity(s.q_body_from_eci_wxyz, s.w_body_eci_rad_s);
    d.h_wheels_N_m_s = wheels_ ? h_rate : WheelVector(0);
    return d;
  };

  double t = t0_s;
  DisturbanceEnvironment env_now = disturbances_.prepare(environment_(t));
  OrbitEnvironment orbit_now = environment_(t);
  long saturated_periods = 0;
  double last_progress = -1.0;
  ClosedLoopSummary& sum = result.summary;

  for (long k = 0; k <= n_periods; ++k) {
    const bool last = (k == n_periods);
    if (!last && options_.cancel && options_.cancel->load(std::memory_order_relaxed)) {
      result.cancelled = true;
      break;
    }
    // Control at t_k (zero-order hold until t_{k+1}).
    const ReferenceAttitude ref = reference_(t);
    const Eigen::Quaterniond q = x.quaternion();
    const Eigen::Vector3d hb = h_body(x);
    const ControlOutput u = controller_.compute(q, x.w_body_eci_rad_s, hb, ref, orbit_now.r_eci_m);
    bool saturated = false;
    if (wheels_) {
      const WheelCommand wc = wheels_->distribute(u.torque_body_N_m);
      motor = wc.motor_torque_N_m;
      saturated = wc.saturated;
    } else {
      torquer_torque = torquer_.apply(u.torque_body_N_m, &saturated);
    }
    sum.max_attitude_error_rad = std::max(sum.max_attitude_error_rad, u.error.angle_rad);
    sum.max_rate_error_rad_s = std::max(sum.max_rate_error_rad_s, u.error.w_rel_body_rad_s.norm());

    const bool record = last || (k % out_every == 0);
    ClosedLoopSample sample;
    if (record) {
      sample.t_s = t;
      sample.q_body_from_eci = q;
      sample.w_body_eci_rad_s = x.w_body_eci_rad_s;
      sample.torque_commanded_N_m = u.torque_body_N_m;
      sample.disturbance = disturbances_.evaluate(q.toRotationMatrix(), env_now);
      sample.disturbance_total_N_m = sample.disturbance.total_N_m();
      sample.disturbance_estimate_N_m = u.disturbance_estimate_N_m;
      sample.wheel_momentum_N_m_s = x.h_wheels_N_m_s;
      sample.wheel_momentum_body_N_m_s = hb;
      sample.attitude_error_rad = u.error.angle_rad;
      sample.error_rotation_vector_rad = u.error.rotation_vector_rad;
      sample.rate_error_body_rad_s = u.error.w_rel_body_rad_s;
      sample.rate_error_rad_s = u.error.w_rel_body_rad_s.norm();
      sample.lyapunov_J = u.lyapunov_J;
      WheelVector h_rate(n_wheels);
      sample.torque_applied_N_m = applied_torque(x, &h_rate);  // momentum_limited reset below
      sample.eps_body_eci_rad_s2 =
          body_.angularAcceleration(x.w_body_eci_rad_s, hb, sample.disturbance_total_N_m + sample.torque_applied_N_m);
    }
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
    const double h = (t_end - t_start) / static_cast<double>(n_sub);
    momentum_limited = false;
    for (long i = 0; i < n_sub; ++i) {
      const double ts = t_start + static_cast<double>(i) * h;
      const double te = (i + 1 == n_sub) ? t_end : t_start + static_cast<double>(i + 1) * h;
      ta = ts;
      tm = ts + 0.5 * (te - ts);
      env_a = env_now;
      env_m = disturbances_.prepare(environment_(tm));
      orbit_now = environment_(te);
      env_b = disturbances_.prepare(orbit_now);
      x = rk4Step(x, ts, te - ts, deriv);
      if (wheels_) {
        // A wheel that reached its momentum limit inside the step stops there: remove the
        // overshoot from the wheel and the matching reaction from the body, so that the total
        // momentum K = J omega + W h is unchanged by the correction.
        const double hmax = wheels_->config().max_momentum_N_m_s;
        const WheelVector clamped = x.h_wheels_N_m_s.cwiseMax(-hmax).cwiseMin(hmax);
        const WheelVector excess = x.h_wheels_N_m_s - clamped;
        if (excess.cwiseAbs().maxCoeff() > 0.0) {
          x.w_body_eci_rad_s += body_.inertia_inverse() * wheels_->bodyMomentum(excess);
          x.h_wheels_N_m_s = clamped;
        }
      }
      env_now = env_b;
      ++sum.integration_steps;
    }
    t = t_end;
    saturated = saturated || momentum_limited;
    if (saturated) ++saturated_periods;
    if (options_.on_control_instant)
      options_.on_control_instant({t_start, t_end - t_start, u.error.angle_rad, u.error.w_rel_body_rad_s.norm(), saturated});
    ++sum.control_periods;
    if (record) {
      sample.saturated = saturated;
      result.samples.push_back(std::move(sample));
    }
    if (options_.progress) {
      const double f = static_cast<double>(k + 1) / static_cast<double>(n_periods);
      if (f - last_progress >= 0.01 || k + 1 == n_periods) {
        options_.progress(f);
        last_progress = f;
      }
    }
  }
  sum.saturated_fraction =
      sum.control_periods > 0 ? static_cast<double>(saturated_periods) / static_cast<double>(sum.control_periods) : 0.0;
  return result;
}

}  // namespace vizir
