#include "core/orbit/numerical_ephemeris.hpp"

#include <algorithm>
#include <sstream>
#include <cmath>
#include <string>

#include "core/math/hermite.hpp"
#include "core/util/errors.hpp"

namespace vizir {
namespace {

struct Rv {
  Eigen::Vector3d r, v;
};

Rv rk4Step(const GravityJ2& g, const Rv& y, double h) {
  // dr/dt = v, dv/dt = a(r): classical RK4.
  const Eigen::Vector3d k1r = y.v, k1v = g.acceleration_m_s2(y.r);
  const Eigen::Vector3d k2r = y.v + 0.5 * h * k1v, k2v = g.acceleration_m_s2(y.r + 0.5 * h * k1r);
  const Eigen::Vector3d k3r = y.v + 0.5 * h * k2v, k3v = g.acceleration_m_s2(y.r + 0.5 * h * k2r);
  const Eigen::Vector3d k4r = y.v + h * k3v, k4v = g.acceleration_m_s2(y.r + h * k3r);
  return Rv{y.r + h / 6.0 * (k1r + 2.0 * k2r + 2.0 * k3r + k4r),
            y.v + h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v)};
}

}  // namespace

NumericalEphemeris::NumericalEphemeris(const StateEci& s0, const GravityJ2& gravity, double t0_s,
                                       double t1_s, const NumericalEphemerisOptions& o)
    : gravity_(gravity) {
  if (!(o.step_s > 0.0) || o.node_stride < 1 || !(t1_s >= t0_s) || !(o.margin_s >= 0.0))
    throw InputError("numerical ephemeris: bad step, stride or span");
  node_dt_ = o.step_s * o.node_stride;
  k_min_ = std::min(0L, static_cast<long>(std::floor((t0_s - o.margin_s) / node_dt_)));
  const long k_max = std::max(1L, static_cast<long>(std::ceil((t1_s + o.margin_s) / node_dt_)));
  if (k_max - k_min_ > 50'000'000L) {
    std::ostringstream msg;
    msg << "the orbit would have to be propagated from t = " << t0_s << " s to t = " << t1_s
        << " s, too far from the epoch (more than " << 50'000'000L * node_dt_
        << " s): bring the routes' start_s closer to the epoch";
    throw InputError(msg.str());
  }
  nodes_.resize(static_cast<size_t>(k_max - k_min_ + 1));
  auto store = [&](long k, const Rv& y) {
    StateEci& n = nodes_[static_cast<size_t>(k - k_min_)];
    n.r_m = y.r;
    n.v_m_s = y.v;
    n.a_m_s2 = gravity_.acceleration_m_s2(y.r);
  };
  const Rv y0{s0.r_m, s0.v_m_s};
  store(0, y0);
  Rv y = y0;
  for (long k = 1; k <= k_max; ++k) {
    for (int i = 0; i < o.node_stride; ++i) y = rk4Step(gravity_, y, o.step_s);
    store(k, y);
  }
  y = y0;
  for (long k = -1; k >= k_min_; --k) {
    for (int i = 0; i < o.node_stride; ++i) y = rk4Step(gravity_, y, -o.step_s);
    store(k, y);
  }
}

StateEci NumericalEphemeris::stateAt(double t_s) const {
  const double x = t_s / node_dt_;
  long k = static_cast<long>(std::floor(x));
  const long k_last = k_min_ + static_cast<long>(nodes_.size()) - 1;
  if (!(t_s >= validFrom_s() && t_s <= validTo_s()))
    throw InputError("ephemeris: t = " + std::to_string(t_s) + " s is outside the integrated span");
  if (k >= k_last) k = k_last - 1;
  const StateEci& n0 = nodes_[static_cast<size_t>(k - k_min_)];
  const StateEci& n1 = nodes_[static_cast<size_t>(k + 1 - k_min_)];
  const Hermite3d h = quinticHermite(n0.r_m, n0.v_m_s, n0.a_m_s2, n1.r_m, n1.v_m_s, n1.a_m_s2,
                                     node_dt_, t_s - static_cast<double>(k) * node_dt_);
  return StateEci{h.p, h.dp, h.ddp};
}

}  // namespace vizir
