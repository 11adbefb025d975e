// The Sun and the Moon over a replay's span, tabulated: ERFA's series (eraEpv00 ~ 28 us,
// eraMoon98 ~ 0.7 us a call here; core/earth/sun.hpp, moon.hpp) evaluated at nodes, the Sun
// every 600 s and the Moon every 60 s, and interpolated by the clamped C2 cubic spline of their
// positions (core/math/cubic_spline.hpp; error 5/384 h^4 |p''''|, about (n h)^4 / 77 of the
// distance: 3e-18 for the Sun, 9e-18 for the Moon, far below rounding). The series' own
// velocities are not used: they are not the derivatives of their positions to better than
// 3e-6 (Moon) and 4e-10 (Sun), which a Hermite interpolation would turn into 2 cm of the
// Moon. Measured against the series: tests/core/telemetry/replay_sky_test.cpp; the series are
// good to ~5e-7 rad and ~10 km. A day of 1 Hz output asks for the Sun and the Moon 86,401
// times: 145 + 1,441 series calls instead (the Sun's series was 70 % of `replay --scenario`).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "core/math/cubic_spline.hpp"
#include "core/time/time_scales.hpp"

namespace vizir {

class SkyTable {
 public:
  static constexpr double kMinNodeStep_s = 60.0;  ///< the denser table's (the Moon's) node step

  SkyTable() = default;
  /// Nodes covering [t0_s, t1_s] (seconds from the clock's epoch).
  SkyTable(const MissionClock& clock, double t0_s, double t1_s);

  bool covers(double t_s) const { return !sun_.empty() && t_s >= t0_s_ && t_s <= t1_s_; }
  /// Unit vector Earth -> Sun in GCRF (sunDirectionEci at the clock's TT), t inside the span.
  Eigen::Vector3d sunDirectionEci(double t_s) const;
  /// Earth centre -> Moon in GCRF, m (moonPositionEci_m), t inside the span.
  Eigen::Vector3d moonPositionEci_m(double t_s) const;

 private:
  double t0_s_ = 0.0, t1_s_ = 0.0;  ///< the span asked for
  CubicSpline3 sun_, moon_;         ///< -r_earth_helio and r_moon, au, at t_s
};

}  // namespace vizir
