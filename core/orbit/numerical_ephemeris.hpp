// Numerically integrated orbit (point mass + optional J2) over a span fixed at construction,
// with cheap dense output.
//
// Integrator: classical 4th-order Runge-Kutta (Butcher, Numerical Methods for ODEs, §23), fixed
// step `step_s` [1 s], from the epoch state at t = 0 forward and backward so that the nodes sit
// on the grid k * step_s * node_stride. Every `node_stride`-th [10] step (r, v, a) is stored,
// a = the model's acceleration at that node. stateAt() evaluates the quintic Hermite interpolant
// through (r, v, a) at the two neighbouring nodes (core/math/hermite.hpp): position, velocity and
// acceleration are the interpolant and its derivatives, so a = dv/dt exactly within an interval
// and the whole is C2.
//
// The span is [t0_s - margin_s, t1_s + margin_s] (margin [60 s]) so that finite differences at
// the ends still work; outside it stateAt throws InputError.
//
// Measured accuracy (tests/core/orbit/ephemeris_test.cpp, a = 6978 km, defaults):
//  - J2 off, vs KeplerEphemeris over one day: position error 1.9e-5 m (e = 0) and 6.2e-5 m
//    (e = 0.1); energy drift 2.5e-13 and |h| drift 1.1e-13 relative (test limits 5 mm, 1e-10).
//  - J2 on: mean nodal regression rate over 14 revolutions within 0.06-0.38 % of the secular
//    -1.5 n J2 (Re/p)^2 cos i for i = 30, 51.6, 97.8 deg (test limit 1 %; the residue is the
//    osculating-vs-mean semi-major axis and J2 short-period terms, not integration error).
//  - Dense output (nodes every 10 s) vs the integrator's own intermediate 1 s steps:
//    1.9e-9 m in r, 5.7e-10 m/s in v, 1.9e-10 m/s^2 in a.
// Cost (tests/bench/frames_orbit_bench.cpp, 2.1 GHz): construction ~5.4 ms CPU per simulated
// day; stateAt ~30 ns.
#pragma once

#include <vector>

#include "core/earth/gravity_j2.hpp"
#include "core/orbit/ephemeris.hpp"

namespace vizir {

struct NumericalEphemerisOptions {
  double step_s = 1.0;   ///< RK4 step
  int node_stride = 10;  ///< store every n-th step (nodes every step_s * node_stride seconds)
  double margin_s = 60.0;
};

class NumericalEphemeris final : public Ephemeris {
 public:
  /// state0_eci: the state at t = 0 (the epoch); its a_m_s2 is ignored.
  NumericalEphemeris(const StateEci& state0_eci, const GravityJ2& gravity, double t0_s,
                     double t1_s, const NumericalEphemerisOptions& options = {});
  StateEci stateAt(double t_s) const override;
  double validFrom_s() const override { return k_min_ * node_dt_; }
  double validTo_s() const override { return (k_min_ + static_cast<long>(nodes_.size()) - 1) * node_dt_; }

  const GravityJ2& gravity() const { return gravity_; }
  /// The stored node at grid index k (t = k * node spacing); for tests.
  double nodeSpacing_s() const { return node_dt_; }

 private:
  GravityJ2 gravity_;
  double node_dt_;
  long k_min_ = 0;
  std::vector<StateEci> nodes_;  ///< nodes_[i] at t = (k_min_ + i) * node_dt_
};

}  // namespace vizir
