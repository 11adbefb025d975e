#include "core/telemetry/replay_sky.hpp"

#include <cmath>
#include <erfa.h>
#include <erfam.h>

namespace vizir {
namespace {

constexpr double kSunStep_s = 600.0, kMoonStep_s = SkyTable::kMinNodeStep_s;

/// The clamped C2 spline through `pos(tt)` at nodes every h from floor(t0 / h) h to
/// ceil(t1 / h) h (at least five: the end slopes are those of the quartic through five nodes).
template <class Pos>
CubicSpline3 tabulate(const MissionClock& clock, double t0_s, double t1_s, double h_s, Pos pos) {
  const double k0 = std::floor(t0_s / h_s), k1 = std::max(k0 + 4.0, std::ceil(t1_s / h_s));
  std::vector<double> t;
  std::vector<Eigen::Vector3d> p;
  for (double k = k0; k <= k1; k += 1.0) {
    t.push_back(k * h_s);
    p.push_back(pos(clock.tt(k * h_s)));
  }
  const Eigen::Vector3d d0 = endSlope(t, p, true), dn = endSlope(t, p, false);
  return CubicSpline3(std::move(t), std::move(p), d0, dn);
}

}  // namespace

SkyTable::SkyTable(const MissionClock& clock, double t0_s, double t1_s)
    : t0_s_(t0_s), t1_s_(t1_s),
      // The Sun from the Earth is minus the Earth's heliocentric position (sun.cpp), in au.
      sun_(tabulate(clock, t0_s, t1_s, kSunStep_s,
                    [](const JulianDate2& tt) {
                      double pvh[2][3], pvb[2][3];
                      eraEpv00(tt.jd1, tt.jd2, pvh, pvb);
                      return Eigen::Vector3d(-pvh[0][0], -pvh[0][1], -pvh[0][2]);
                    })),
      moon_(tabulate(clock, t0_s, t1_s, kMoonStep_s, [](const JulianDate2& tt) {
        double pv[2][3];
        eraMoon98(tt.jd1, tt.jd2, pv);
        return Eigen::Vector3d(pv[0][0], pv[0][1], pv[0][2]);
      })) {}

Eigen::Vector3d SkyTable::sunDirectionEci(double t_s) const { return sun_.at(t_s).p.normalized(); }

Eigen::Vector3d SkyTable::moonPositionEci_m(double t_s) const { return moon_.at(t_s).p * ERFA_DAU; }

}  // namespace vizir
