// SGP4/SDP4: the NORAD analytic propagator of two-line element sets, as revised in Vallado,
// Crawford, Hujsak and Kelso, "Revisiting Spacetrack Report #3", AIAA 2006-6753 (cited "VCHK"
// below; sections by their titles, the code of its appendix by routine: sgp4init, initl, sgp4,
// and for periods >= 225 min the deep-space routines dscom, dpper, dsinit, dspace).
//  - WGS-72 constants, as the paper recommends for TLEs ("Gravitational constants"): mu =
//    398600.8 km^3/s^2, Re = 6378.135 km, xke = 60 / sqrt(Re^3 / mu), J2 = 0.001082616,
//    J3 = -0.00000253881, J4 = -0.00000165597.
//  - "Improved" operation mode ('i', the paper's "opsmode"): GMST of the epoch from the IAU-82
//    series (gstime), no AFSPC node wrap in the Lyddane branch.
//  - Output in TEME (true equator, mean equinox of date), km and km/s, at tsince minutes from the
//    element set's epoch. Errors as the paper numbers them ("Error codes").
// Verified against the paper's verification set (SGP4-VER.TLE) and the reference output of
// Vallado's C++ (tcppver.out), read from Debian's python3-sgp4: tests/core/orbit/sgp4_test.cpp.
// propagate() is const and keeps no state: the deep-space resonance integration restarts from
// the epoch at each call (VCHK's "epoch restart"; the 720-min steps land on the same grid, so it
// gives the same numbers as resuming), so one Sgp4 may be used from many threads.
#pragma once

#include <Eigen/Core>

#include "core/orbit/sgp4_record.hpp"

namespace vizir {

/// VCHK "Error codes" (1-6; 5, sub-orbital epoch elements, is not raised by the revised code).
enum class Sgp4Error {
  None = 0,
  MeanEccentricity = 1,       ///< mean e outside [0, 1) (drag has decayed the orbit)
  MeanMotion = 2,             ///< mean motion <= 0
  PerturbedEccentricity = 3,  ///< deep space: e with lunisolar periodics outside [0, 1]
  SemiLatusRectum = 4,        ///< p < 0
  Decayed = 6,                ///< radius below one Earth radius
};

/// "the satellite has decayed (radius below one Earth radius)" ...: for messages.
const char* sgp4ErrorText(Sgp4Error e);

/// The mean elements of a TLE in SGP4's units (sgp4init's arguments).
struct Sgp4Elements {
  double epoch_days_1950 = 0.0;  ///< epoch, UTC days since 1949 Dec 31 0h (JD - 2433281.5)
  double bstar_per_er = 0.0;     ///< B*, 1 / Earth radii
  double e = 0.0;
  double i_rad = 0.0, raan_rad = 0.0, argp_rad = 0.0, mean_anomaly_rad = 0.0;
  double n_kozai_rad_min = 0.0;  ///< mean motion as the TLE gives it (Kozai), rad/min
};

struct Sgp4State {
  Sgp4Error error = Sgp4Error::None;
  Eigen::Vector3d r_teme_km = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_teme_km_s = Eigen::Vector3d::Zero();
};

class Sgp4 {
 public:
  /// sgp4init. An element set that fails at the epoch keeps that error: initError().
  explicit Sgp4(const Sgp4Elements& elements);
  /// State at tsince minutes from the epoch. For Decayed the state is still filled (as in VCHK);
  /// for the other errors it is zero.
  Sgp4State propagate(double tsince_min) const;
  Sgp4Error initError() const { return init_error_; }
  /// SDP4 branch (period >= 225 min): lunisolar terms, resonances.
  bool deepSpace() const { return rec_.deep_space; }

 private:
  sgp4_detail::Record rec_;
  Sgp4Error init_error_ = Sgp4Error::None;
};

}  // namespace vizir
