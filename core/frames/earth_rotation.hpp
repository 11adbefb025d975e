// ECI (GCRF) -> ECEF (ITRF, polar motion neglected) rotation, fast and exact to ~1e-13 rad.
//
// Definition (doc/formats.md §1.3, binding): R_ecef_from_eci(t) = ERFA
// eraC2t06a(TT, UT1, xp = 0, yp = 0), IAU 2006/2000A, CIO based. eraC2t06a is
//     rc2i = eraC2i06a(TT)                 (GCRS -> CIRS: precession-nutation, CIP X, Y and s)
//     era  = eraEra00(UT1)                 (Earth rotation angle, IERS Conventions 2010 eq 5.15)
//     sp   = eraSp00(TT)                   (TIO locator s' = -47 uas * T; tiny but not zero)
//     rpom = eraPom00(xp = 0, yp = 0, sp)  (= R3(s') when xp = yp = 0, so NOT the identity)
//     R    = eraC2tcio(rc2i, era, rpom)    (= rpom * R3(era) * rc2i, IERS 2010 eq 5.1)
// We reproduce exactly that chain, except that rc2i (the expensive part, ~1300-term nutation
// series, depends on TT only and changes by < 1e-6 rad per hour apart from the slow precession)
// is interpolated: its nine elements are tabulated at nodes every `node_step_s` (300 s) and
// interpolated by a 4-point Lagrange cubic, then re-orthonormalised by one Newton step of the
// polar decomposition, R <- R (3 I - R^T R) / 2. era, sp and eraC2tcio are evaluated exactly.
// Measured (tests/core/frames/earth_rotation_test.cpp): max angle to eraC2t06a over 300 random
// times in a day 2.3e-16 rad (limit 1e-11). Speed (tests/bench/frames_orbit_bench.cpp, 2.1 GHz):
// ~120 ns against ~25 us for eraC2t06a, a ratio of ~200.
//
// Thread safety: all const methods may be called concurrently. `prepare(t0, t1)` fills the node
// table for a span up front (call it before sharing the object across threads; it is not
// synchronised with concurrent readers). A time outside the prepared span still works: its nodes
// are computed on first use into a mutex-guarded cache (slower, then cached).
#pragma once

#include <Eigen/Core>
#include <map>
#include <memory>
#include <mutex>
#include <vector>

#include "core/time/time_scales.hpp"

namespace vizir {

/// The Earth's rotation pole (CIP) in GCRF at TT: the third row of eraC2i06a's matrix (the pole
/// of the J2 field, core/orbit/numerical_ephemeris.hpp).
Eigen::Vector3d earthPoleEci(const JulianDate2& tt);

class EarthRotation {
 public:
  explicit EarthRotation(const MissionClock& clock, double node_step_s = 300.0);
  explicit EarthRotation(const JulianDate2& epoch_utc, double node_step_s = 300.0);

  /// Precompute the rc2i nodes covering [t0_s, t1_s] (plus the interpolation stencil).
  void prepare(double t0_s, double t1_s);

  /// ITRF coordinates of a vector from its GCRF coordinates: v_ecef = R * v_eci.
  Eigen::Matrix3d R_ecef_from_eci(double t_s) const;
  Eigen::Matrix3d R_eci_from_ecef(double t_s) const { return R_ecef_from_eci(t_s).transpose(); }

  /// The reference: a direct eraC2t06a(TT, UT1, 0, 0) call (~100x slower). For tests/benchmarks.
  Eigen::Matrix3d R_ecef_from_eci_direct(double t_s) const;

  /// The GCRS -> CIRS matrix (eraC2i06a(TT)), interpolated as above. Its third row is the CIP
  /// (the Earth's rotation pole) in GCRF.
  Eigen::Matrix3d R_cirs_from_eci(double t_s) const;

  /// Earth rotation angle eraEra00(UT1), rad in [0, 2 pi).
  double earthRotationAngle_rad(double t_s) const;

  const MissionClock& clock() const { return clock_; }

 private:
  const Eigen::Matrix<double, 9, 1>& node(long k) const;  ///< rc2i at t = k * step, row major
  Eigen::Matrix<double, 9, 1> computeNode(long k) const;

  MissionClock clock_;
  double step_s_;
  long prepared_k0_ = 0;
  std::vector<Eigen::Matrix<double, 9, 1>> prepared_;  ///< nodes k0 .. k0 + size - 1
  mutable std::mutex mutex_;
  mutable std::map<long, Eigen::Matrix<double, 9, 1>> lazy_;  ///< nodes outside the prepared span
};

}  // namespace vizir
