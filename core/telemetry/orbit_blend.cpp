#include "core/telemetry/orbit_blend.hpp"

#include <algorithm>
#include <cmath>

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

}  // namespace

OrbitBlend::OrbitBlend(const std::vector<double>& t_s, const std::vector<StateEci>& states,
                       const GravityJ2& gravity, double max_step_s)
    : t_(t_s) {
  if (t_.size() < 2 || states.size() != t_.size())
    throw InputError("orbit replay: need at least two position samples");
  arcs_.resize(t_.size() - 1);
  for (size_t k = 0; k + 1 < t_.size(); ++k) {
    const double h = t_[k + 1] - t_[k];
    if (!(h > 0.0)) throw InputError("orbit replay: sample times must increase strictly");
    const int steps = std::max(1, static_cast<int>(std::ceil(h / max_step_s)));
    Arc& arc = arcs_[k];
    arc.h_s = h / steps;
    arc.fwd.resize(static_cast<size_t>(steps) + 1);
    arc.bwd.resize(static_cast<size_t>(steps) + 1);
    arc.fwd.front() = withAcc(states[k], gravity);
    arc.bwd.back() = withAcc(states[k + 1], gravity);
    for (int j = 0; j < steps; ++j) {
      arc.fwd[static_cast<size_t>(j) + 1] = rk4(arc.fwd[static_cast<size_t>(j)], arc.h_s, gravity);
      const size_t b = static_cast<size_t>(steps - j);
      arc.bwd[b - 1] = rk4(arc.bwd[b], -arc.h_s, gravity);
    }
  }
}

StateEci OrbitBlend::at(double t_s) const {
  const double t = std::clamp(t_s, t_.front(), t_.back());
  size_t k = static_cast<size_t>(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin());
  k = std::clamp<size_t>(k, 1, t_.size() - 1) - 1;
  const Arc& arc = arcs_[k];
  const double h = t_[k + 1] - t_[k], s = t - t_[k];
  const size_t nodes = arc.fwd.size();
  const size_t j = std::min(nodes - 2, static_cast<size_t>(s / arc.h_s));
  const double u = s - double(j) * arc.h_s;
  auto read = [&](const std::vector<StateEci>& a) {
    return quinticHermite(a[j].r_m, a[j].v_m_s, a[j].a_m_s2, a[j + 1].r_m, a[j + 1].v_m_s,
                          a[j + 1].a_m_s2, arc.h_s, u);
  };
  const Hermite3d f = read(arc.fwd), b = read(arc.bwd);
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
