// Analytic two-body propagation with universal variables (Curtis, Orbital Mechanics for
// Engineering Students, 3rd ed., algorithms 3.3-3.4; Stumpff functions eqs 3.52-3.53). Robust for
// circular (e = 0), elliptic, parabolic and hyperbolic orbits. For elliptic orbits the time is
// first reduced modulo the period so that the Newton iteration stays short for any span.
// Accuracy: returns to the initial state after whole periods to < 1e-5 m (e = 0 ... 0.7), energy
// and angular momentum to 1e-13 (tests/core/orbit/ephemeris_test.cpp); cost ~180 ns a call.
#pragma once

#include "core/orbit/ephemeris.hpp"

namespace vizir {

class KeplerEphemeris final : public Ephemeris {
 public:
  /// state0 at t0_s (its a_m_s2 is ignored); valid for every t (validFrom/To = -/+ 1e12 s).
  KeplerEphemeris(const StateEci& state0, double t0_s, double mu_m3_s2);
  StateEci stateAt(double t_s) const override;
  double validFrom_s() const override { return -1e12; }
  double validTo_s() const override { return 1e12; }

 private:
  StateEci s0_;
  double t0_s_, mu_, alpha_;  ///< alpha = 1/a, 1/m
};

}  // namespace vizir
