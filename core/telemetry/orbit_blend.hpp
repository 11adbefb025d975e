// Orbit-aware position replay between telemetry samples (issue 8 item 3): on [t_k, t_k+1] the
// state is propagated forward from sample k and backward from sample k+1 under two-body + J2
// (core/earth/gravity_j2.hpp, RK4, step <= 10 s), and the two arcs are blended with the quintic
// smoothstep w(tau) = 10 tau^3 - 15 tau^4 + 6 tau^5 (C2 weight, w = 0, 1 at the ends):
//   r = (1 - w) r_f + w r_b,  v = (1 - w) v_f + w v_b + w' (r_b - r_f).
// At the samples it reproduces them exactly (r and v), so the replay is C1 in r; between
// them it stays on the orbit, so hourly samples do not cut through the Earth as a cubic through
// positions would. Arcs are stored at the RK4 nodes and read by quintic Hermite on (r, v, a).
// Accuracy is that of the force model over half the interval (measured in
// tests/core/telemetry/orbit_blend_test.cpp: README).
#pragma once

#include <vector>

#include "core/earth/gravity_j2.hpp"
#include "core/frames/state.hpp"

namespace vizir {

class OrbitBlend {
 public:
  OrbitBlend() = default;
  /// Samples (t, r, v) with strictly increasing times, at least two.
  OrbitBlend(const std::vector<double>& t_s, const std::vector<StateEci>& states,
             const GravityJ2& gravity, double max_step_s = 10.0);
  StateEci at(double t_s) const;  ///< clamped to the samples' span
  double t0_s() const { return t_.front(); }
  double t1_s() const { return t_.back(); }
  bool empty() const { return t_.empty(); }

 private:
  struct Arc {
    double h_s = 0.0;              ///< node spacing
    std::vector<StateEci> fwd, bwd;  ///< at t_k + j h_s, j = 0 .. nodes-1
  };
  std::vector<double> t_;
  std::vector<Arc> arcs_;
};

}  // namespace vizir
