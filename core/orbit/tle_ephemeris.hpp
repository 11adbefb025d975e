// The spacecraft's orbit from a TLE (scenario `"orbit": {"kind": "tle", ...}`): SGP4/SDP4
// (sgp4.hpp) in TEME, turned into GCRF with ERFA as Vallado, Crawford, Hujsak and Kelso 2006
// (AIAA 2006-6753, §"TEME") advise: TEME -> TOD by the equation of the equinoxes, then the
// IAU 2006/2000A precession-nutation (core/frames/celestial_frames.hpp, R_frame_from_gcrf(TEME)
// = R3(EqE) N P B). Times: t_s elapsed seconds from the mission epoch; SGP4's tsince counts
// elapsed minutes from the TLE's epoch (both UTC, through TAI: a leap second between them is a
// second).
//  - r, v: SGP4's, v_gcrf = R^T v_teme + (dR^T/dt) r_teme (the frame's drift, 5e-5 m/s at LEO).
//  - a: the derivative of SGP4's velocity by a central difference over +-1 s (its truncation is
//    ~1e-7 of |a| in LEO), rotated like v.
//  - The rotation is tabulated every 600 s over the span given at construction and interpolated
//    linearly (as FrameOfDate: < 1e-9 mas); outside the table it is computed at t.
// Throws NoSolutionError at a time SGP4 cannot propagate to (decay, eccentricity out of range),
// naming the time and the error.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "core/orbit/ephemeris.hpp"
#include "core/orbit/sgp4.hpp"
#include "core/orbit/tle.hpp"
#include "core/time/time_scales.hpp"

namespace vizir {

class TleEphemeris final : public Ephemeris {
 public:
  /// [t0_s, t1_s]: the span the caller will sample (tabulated rotation; any t is accepted).
  /// Throws NoSolutionError when the elements fail at their epoch.
  TleEphemeris(const Tle& tle, const MissionClock& clock, double t0_s, double t1_s);
  StateEci stateAt(double t_s) const override;
  double validFrom_s() const override { return -1e12; }
  double validTo_s() const override { return 1e12; }

  /// SGP4's tsince at t_s, minutes from the TLE's epoch.
  double tsince_min(double t_s) const { return tsince0_min_ + t_s / 60.0; }
  /// SGP4's TEME state at t_s in m and m/s (a not set); throws as stateAt.
  StateEci stateTeme(double t_s) const;

 private:
  Eigen::Matrix3d R_teme_from_gcrf(double t_s, Eigen::Matrix3d* dR_dt) const;

  Sgp4 sgp4_;
  MissionClock clock_;
  std::string name_;     ///< "TLE 25544", for messages
  double tsince0_min_;   ///< tsince at t = 0
  double node0_s_ = 0.0;
  std::vector<Eigen::Matrix3d> nodes_;  ///< R_teme_from_gcrf at node0_s_ + 600 s k
};

}  // namespace vizir
