// The reference frames CCSDS messages name (ODM 502.0-B-2 annex A / SANA registry), related to
// GCRF (this project's ECI) by ERFA, IAU 2006/2000A (IERS Conventions 2010 ch. 5):
//   EME2000 (J2000): the mean equator and equinox of J2000, GCRF turned by the frame bias B
//     (eraBp06 rb; dalpha0 = -14.6 mas, xi0 = -16.617 mas, eta0 = -6.819 mas: 23 mas, ~0.8 m at
//     7000 km);
//   MOD: mean of date, P B (eraBp06 rbp);
//   TOD: true of date, N P B (eraPnm06a);
//   TEME: the true equator and mean equinox of date (SGP4's frame), R3(EqE) TOD with EqE the
//     equation of the equinoxes eraEe06a (Vallado, Crawford, Hujsak, Kelso 2006, AIAA 2006-6753
//     §"TEME": r_TEME = R3(GAST - GMST) r_TOD);
//   GTOD (Greenwich true of date, pseudo Earth-fixed): R3(GAST) TOD, GAST = eraGst06a;
//   ITRF*: earth_rotation.hpp (eraC2t06a without polar motion), the project's ECEF.
// Of date = at the instant of each sample, or at REF_FRAME_EPOCH when a file gives one.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "core/frames/earth_rotation.hpp"
#include "core/frames/state.hpp"
#include "core/time/time_scales.hpp"

namespace vizir {

enum class CelestialFrame { Gcrf, Eme2000, Mod, Tod, Teme, Gtod, Itrf };

/// GCRF, ICRF, EME2000, J2000, MOD, TOD, TEME, GTOD, ITRF* (e.g. ITRF2014, ITRF-93),
/// case-insensitive; nullopt for any other name.
std::optional<CelestialFrame> celestialFrameNamed(const std::string& name);

/// True for ITRF and GTOD (rotating with the Earth).
bool earthFixed(CelestialFrame f);

/// v_frame = R v_gcrf for the frame of date at TT `tt` and UT1 `ut1` (two-part JDs).
Eigen::Matrix3d R_frame_from_gcrf(CelestialFrame f, const JulianDate2& tt, const JulianDate2& ut1);

/// The same at t_s of `clock`.
Eigen::Matrix3d R_frame_from_gcrf(CelestialFrame f, const MissionClock& clock, double t_s);

/// R_frame_from_gcrf along a file's samples, fast: EME2000 is constant; the precession-nutation
/// of MOD, TOD, TEME (and GTOD's) is linear between nodes every 600 s (its fastest terms, 0.1"
/// at 13.7 days, leave < 1e-9 mas); GTOD adds R3(GMST + EqE) exactly at t (eraGmst06); ITRF is
/// earth_rotation.hpp. Not thread-safe (a reader's cache).
class FrameOfDate {
 public:
  FrameOfDate(CelestialFrame f, const JulianDate2& epoch_utc);
  CelestialFrame frame() const { return frame_; }
  Eigen::Matrix3d R_frame_from_gcrf(double t_s);

 private:
  struct Node {
    Eigen::Matrix3d R;
    double ee = 0.0;
  };
  const Node& node(long k);
  CelestialFrame frame_;
  MissionClock clock_;
  std::shared_ptr<EarthRotation> earth_;
  Eigen::Matrix3d constant_ = Eigen::Matrix3d::Identity();
  std::map<long, Node> nodes_;
};

/// A state given in the inertial frame of date t_of_date_s (not ITRF: eci_ecef.hpp) turned into
/// GCRF: r = R^T r_f, v = R^T v_f + (dR^T/dt) r_f (the derivative by a central difference over
/// +-1 s; ~1e-10 rad/s of precession-nutation: mm/s at LEO). `frozen`: a frame fixed at
/// t_of_date_s (a REF_FRAME_EPOCH), so dR/dt = 0.
StateEci stateToGcrf(FrameOfDate& frame, double t_of_date_s, const Eigen::Vector3d& r_f,
                     const Eigen::Vector3d& v_f, bool frozen);

}  // namespace vizir
