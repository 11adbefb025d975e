#include "core/telemetry/orbit_blend.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/math/hermite.hpp"
#include "core/util/errors.hpp"

namespace vizir {
namespace {

StateEci withAcc(StateEci s, const GravityJ2& g) {
  s.a_m_s2 = g.acceleration_m_s2(s.r_m);
  return s;
}

StateEci rk4(const StateEci& s, double h, const GravityJ2& g) {
  const Eigen::Vector3d r = s.r_m, v = s.v_m_s;
  const Eigen::Vector3d a1 = s.a_m_s2;
  const Eigen::Vector3d r2 = r + 0.5 * h * v, v2 = v + 0.5 * h * a1;
  const Eigen::Vector3d a2 = g.acceleration_m_s2(r2);
  const Eigen::Vector3d r3 = r + 0.5 * h * v2, v3 = v + 0.5 * h * a2;
  const Eigen::Vector3d a3 = g.acceleration_m_s2(r3);
  const Eigen::Vector3d r4 = r + h * v3, v4 = v + h * a3;
  const Eigen::Vector3d a4 = g.acceleration_m_s2(r4);
  StateEci out;
  out.r_m = r + h / 6.0 * (v + 2.0 * v2 + 2.0 * v3 + v4);
  out.v_m_s = v + h / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
  return withAcc(out, g);
}

int stepsOf(double h, double max_step_s) { return std::max(1, static_cast<int>(std::ceil(h / max_step_s))); }

}  // namespace

OrbitBlend::OrbitBlend(std::vector<double> t_s, std::vector<StateRvEci> states, const GravityJ2& gravity,
                       double max_step_s)
    : gravity_(gravity), max_step_s_(max_step_s), t_(std::move(t_s)), x_(std::move(states)) {
  if (t_.size() < 2 || x_.size() != t_.size())
    throw InputError("orbit replay: need at least two position samples");
  bool multi = false;
  for (size_t k = 0; k + 1 < t_.size(); ++k) {
    const double h = t_[k + 1] - t_[k];
    if (!(h > 0.0)) throw InputError("orbit replay: sample times must increase strictly");
    multi |= stepsOf(h, max_step_s_) > 1;
  }
  if (!multi) return;
  first_.resize(t_.size());  // first_[k + 1] - first_[k]: interval k's stored nodes
  for (size_t k = 0; k + 1 < t_.size(); ++k) {
    const int steps = stepsOf(t_[k + 1] - t_[k], max_step_s_);
    first_[k + 1] = first_[k] + (steps > 1 ? 2 * static_cast<size_t>(steps) : 0);
  }
  nodes_.resize(first_.back());
  for (size_t k = 0; k + 1 < t_.size(); ++k) {
    const int steps = stepsOf(t_[k + 1] - t_[k], max_step_s_);
    if (steps == 1) continue;
    const double h_s = (t_[k + 1] - t_[k]) / steps;
    Node* fwd = &nodes_[first_[k]];  // j = 1 .. steps
    Node* bwd = fwd + steps;         // j = 0 .. steps - 1
    StateEci f = sample(k), b = sample(k + 1);
    for (int j = 0; j < steps; ++j) {
      f = rk4(f, h_s, gravity_);
      fwd[j] = Node{f.r_m, f.v_m_s};
      b = rk4(b, -h_s, gravity_);
      bwd[steps - 1 - j] = Node{b.r_m, b.v_m_s};
    }
  }
}

StateEci OrbitBlend::sample(size_t k) const {
  return withAcc(StateEci{x_[k].r_m, x_[k].v_m_s, Eigen::Vector3d::Zero()}, gravity_);
}

StateEci OrbitBlend::node(size_t k, int steps, bool forward, size_t j) const {
  const size_t last = static_cast<size_t>(steps);
  if (forward && j == 0) return sample(k);
  if (!forward && j == last) return sample(k + 1);
  if (steps == 1) {  // not stored: the one step, as the build would have taken it
    const double h_s = t_[k + 1] - t_[k];
    return forward ? rk4(sample(k), h_s, gravity_) : rk4(sample(k + 1), -h_s, gravity_);
  }
  const Node& n = nodes_[first_[k] + (forward ? j - 1 : last + j)];
  return withAcc(StateEci{n.r_m, n.v_m_s, Eigen::Vector3d::Zero()}, gravity_);
}

StateEci OrbitBlend::at(double t_s) const {
  const double t = std::clamp(t_s, t_.front(), t_.back());
  size_t k = static_cast<size_t>(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin());
  k = std::clamp<size_t>(k, 1, t_.size() - 1) - 1;
  const double h = t_[k + 1] - t_[k], s = t - t_[k];
  const int steps = stepsOf(h, max_step_s_);
  const double h_s = h / steps;
  const size_t j = std::min(static_cast<size_t>(steps) - 1, static_cast<size_t>(s / h_s));
  const double u = s - double(j) * h_s;
  auto read = [&](bool forward) {
    const StateEci a = node(k, steps, forward, j), b = node(k, steps, forward, j + 1);
    return quinticHermite(a.r_m, a.v_m_s, a.a_m_s2, b.r_m, b.v_m_s, b.a_m_s2, h_s, u);
  };
  const Hermite3d f = read(true), b = read(false);
  const double tau = s / h;
  const double w = tau * tau * tau * (10.0 + tau * (-15.0 + 6.0 * tau));
  const double dw = 30.0 * tau * tau * (1.0 - tau) * (1.0 - tau) / h;
  const double ddw = 60.0 * tau * (1.0 - tau) * (1.0 - 2.0 * tau) / (h * h);
  StateEci out;
  out.r_m = (1.0 - w) * f.p + w * b.p;
  out.v_m_s = (1.0 - w) * f.dp + w * b.dp + dw * (b.p - f.p);
  out.a_m_s2 = (1.0 - w) * f.ddp + w * b.ddp + 2.0 * dw * (b.dp - f.dp) + ddw * (b.p - f.p);
  return out;
}

}  // namespace vizir
