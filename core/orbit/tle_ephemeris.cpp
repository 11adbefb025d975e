#include "core/orbit/tle_ephemeris.hpp"

#include <cmath>
#include <cstdio>

#include "core/frames/celestial_frames.hpp"
#include "core/util/errors.hpp"

namespace vizir {
namespace {

constexpr double kNodeStep_s = 600.0;
constexpr double kDifferenceStep_s = 1.0;  // for the acceleration

std::string tleName(const Tle& t) { return "TLE " + t.satellite_number; }

}  // namespace

TleEphemeris::TleEphemeris(const Tle& tle, const MissionClock& clock, double t0_s, double t1_s)
    : sgp4_(sgp4Elements(tle)), clock_(clock), name_(tleName(tle)) {
  // Elapsed minutes from the TLE's epoch to the mission's, through TAI (days since J2000).
  const MissionClock tle_clock(tleEpochUtc(tle));
  const JulianDate2 a = clock_.tai(0.0), b = tle_clock.tai(0.0);
  tsince0_min_ = ((a.jd1 - b.jd1) + (a.jd2 - b.jd2)) * 1440.0;
  if (sgp4_.initError() != Sgp4Error::None && sgp4_.initError() != Sgp4Error::Decayed)
    throw NoSolutionError("orbit (" + name_ + "): SGP4 cannot start from these elements: " +
                          sgp4ErrorText(sgp4_.initError()));
  if (!(t1_s >= t0_s) || !std::isfinite(t0_s) || !std::isfinite(t1_s)) return;
  const double k0 = std::floor((t0_s - kNodeStep_s) / kNodeStep_s);
  const double k1 = std::ceil((t1_s + kNodeStep_s) / kNodeStep_s);
  if (k1 - k0 > 1e5) return;  // beyond 2 years: every call computes its own rotation
  node0_s_ = k0 * kNodeStep_s;
  for (double k = k0; k <= k1; ++k)
    nodes_.push_back(R_frame_from_gcrf(CelestialFrame::Teme, clock_, k * kNodeStep_s));
}

Eigen::Matrix3d TleEphemeris::R_teme_from_gcrf(double t_s, Eigen::Matrix3d* dR_dt) const {
  const double x = (t_s - node0_s_) / kNodeStep_s;
  if (!nodes_.empty() && x >= 0.0 && x <= double(nodes_.size() - 1)) {
    const size_t k = std::min(static_cast<size_t>(x), nodes_.size() - 2);
    const double f = x - double(k);
    const Eigen::Matrix3d d = nodes_[k + 1] - nodes_[k];
    if (dR_dt) *dR_dt = d / kNodeStep_s;
    return nodes_[k] + f * d;
  }
  if (dR_dt)
    *dR_dt = (R_frame_from_gcrf(CelestialFrame::Teme, clock_, t_s + 1.0) -
              R_frame_from_gcrf(CelestialFrame::Teme, clock_, t_s - 1.0)) / 2.0;
  return R_frame_from_gcrf(CelestialFrame::Teme, clock_, t_s);
}

StateEci TleEphemeris::stateTeme(double t_s) const {
  const Sgp4State s = sgp4_.propagate(tsince_min(t_s));
  if (s.error != Sgp4Error::None) {
    char when[160];
    std::snprintf(when, sizeof when, "at t = %.3f s (%s, %.1f min from the TLE's epoch)", t_s,
                  formatUtcIso8601(clock_.utc(t_s)).c_str(), tsince_min(t_s));
    throw NoSolutionError("orbit (" + name_ + "): " + when + ": SGP4 stops: " + sgp4ErrorText(s.error));
  }
  StateEci out;
  out.r_m = s.r_teme_km * 1e3;
  out.v_m_s = s.v_teme_km_s * 1e3;
  return out;
}

StateEci TleEphemeris::stateAt(double t_s) const {
  StateEci teme = stateTeme(t_s);
  const double h = kDifferenceStep_s;
  teme.a_m_s2 = (stateTeme(t_s + h).v_m_s - stateTeme(t_s - h).v_m_s) / (2.0 * h);
  Eigen::Matrix3d dR;
  const Eigen::Matrix3d R = R_teme_from_gcrf(t_s, &dR);
  StateEci out;
  out.r_m = R.transpose() * teme.r_m;
  out.v_m_s = R.transpose() * teme.v_m_s + dR.transpose() * teme.r_m;
  out.a_m_s2 = R.transpose() * teme.a_m_s2;
  return out;
}

}  // namespace vizir
