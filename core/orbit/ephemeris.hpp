// One interface for every source of the spacecraft's translational motion.
#pragma once

#include "core/frames/state.hpp"

namespace vizir {

class Ephemeris {
 public:
  virtual ~Ephemeris() = default;
  /// State in ECI (GCRF) at t_s seconds after the epoch: r, v and the acceleration of the
  /// model (gravity as modelled; for a table, the interpolant's second derivative).
  /// Throws InputError outside validFrom_s()..validTo_s().
  virtual StateEci stateAt(double t_s) const = 0;
  virtual double validFrom_s() const = 0;
  virtual double validTo_s() const = 0;
};

}  // namespace vizir
