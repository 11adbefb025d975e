// Orbit-aware position replay between telemetry samples (doc/models.md §10): on [t_k, t_k+1] the
// state is propagated forward from sample k and backward from sample k+1 under two-body + J2
// (core/earth/gravity_j2.hpp, RK4, step <= 10 s), and the two arcs are blended with the quintic
// smoothstep w(tau) = 10 tau^3 - 15 tau^4 + 6 tau^5 (C2 weight, w = 0, 1 at the ends):
//   r = (1 - w) r_f + w r_b,  v = (1 - w) v_f + w v_b + w' (r_b - r_f).
// At the samples it reproduces them exactly (r and v), so the replay is C1 in r; between
// them it stays on the orbit, so hourly samples do not cut through the Earth as a cubic through
// positions would. Arcs are stored at the RK4 nodes and read by quintic Hermite on (r, v, a).
// Accuracy is that of the force model over half the interval (measured in
// tests/core/telemetry/orbit_blend_test.cpp: README).
// Storage: the samples (t, r, v) and, for intervals longer than one RK4 step, the inner nodes
// (r, v; a is gravity at r, recomputed when read). An interval of one step (dense telemetry,
// e.g. 1 Hz) stores nothing more: its two RK4 steps are taken when it is read, the same
// arithmetic as at build time, so ten days at 1 Hz take 56 bytes a sample, not ~380.
#pragma once

#include <vector>

#include "core/earth/gravity_j2.hpp"
#include "core/frames/state.hpp"

namespace vizir {

class OrbitBlend {
 public:
  OrbitBlend() = default;
  /// Samples (t, r, v) with strictly increasing times, at least two; kept as given (moved in
  /// by a caller that no longer needs them: no copy of a long series).
  OrbitBlend(std::vector<double> t_s, std::vector<StateRvEci> states, const GravityJ2& gravity,
             double max_step_s = 10.0);
  StateEci at(double t_s) const;  ///< clamped to the samples' span
  double t0_s() const { return t_.front(); }
  double t1_s() const { return t_.back(); }
  bool empty() const { return t_.empty(); }

 private:
  using Node = StateRvEci;
  StateEci sample(size_t k) const;  ///< with its acceleration
  /// Interval k's forward (from sample k) or backward (from sample k+1) arc at node j of
  /// `steps` (0: at sample k), with its acceleration.
  StateEci node(size_t k, int steps, bool forward, size_t j) const;

  GravityJ2 gravity_{};
  double max_step_s_ = 10.0;
  std::vector<double> t_;
  std::vector<Node> x_;  ///< the samples
  /// Intervals of several steps: their first stored node in nodes_ (fwd j = 1..steps, then bwd
  /// j = 0..steps-1); one-step intervals are not stored (first_.empty() when none is longer).
  std::vector<size_t> first_;
  std::vector<Node> nodes_;
};

}  // namespace vizir
