// Imaging windows (core/opportunity/window_search.hpp) against an independent brute force: the
// spacecraft's positions from the orbit (the ephemeris), the Earth's rotation from ERFA's
// eraC2t06a chain called here (eraC2i06a every 60 s, eraEra00, eraSp00, eraPom00 every second),
// the Sun from eraEpv00, targets placed by GeographicLib, the conditions sampled every second
// over a day. Every brute-force window must be found, its edges within 1 s, and no other.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <GeographicLib/Geocentric.hpp>
#include <erfa.h>

#include "core/mission/mission_json.hpp"
#include "core/opportunity/window_search.hpp"
#include "core/orbit/make_ephemeris.hpp"
#include "core/time/time_scales.hpp"

namespace vizir {
namespace {

constexpr double kDay_s = 86400.0;
constexpr double kDeg = M_PI / 180.0;

Mission dayMission() {
  Mission m = loadMission(VIZIR_SOURCE_DIR "/resources/missions/demo.json");
  m.spacecraft.max_off_nadir_deg = 55.0;
  m.imaging = ImagingSpec{10.0, 20.0};
  return m;
}

TargetSpec point(const std::string& name, double lat, double lon) {
  TargetSpec t;
  t.name = name;
  t.point_deg = {lat, lon};
  return t;
}

std::vector<TargetSpec> dayTargets() {
  TargetSpec area;
  area.name = "area near Moscow";
  area.kind = TargetKind::Area;
  area.polygon_deg = {{55.5, 37.2}, {55.5, 37.9}, {55.9, 37.9}, {55.9, 37.2}};
  return {point("Paris", 48.85, 2.35), point("Longyearbyen", 78.22, 15.65),
          point("Singapore", 1.35, 103.82), point("Ushuaia", -54.8, -68.3),
          point("Alert", 82.5, -62.3), point("Lima", -12.05, -77.04), point("Anchorage", 61.2, -149.9),
          point("Cape Town", -33.92, 18.42), area};
}

struct Brute {
  double t0, t1;         // first and last sample inside
  double min_off_nadir;  // over the samples
  double edge0 = 0.0, edge1 = 0.0;  // the edges bisected to 1 ms with the same conditions
};

// The conditions at whole seconds, computed without core/opportunity or core/frames.
std::vector<std::vector<Brute>> bruteForce(const Mission& m, const std::vector<TargetSpec>& targets) {
  const JulianDate2 epoch = *utcToJulianDate(*parseUtcIso8601(m.epoch_utc));
  const MissionClock clock(epoch);
  const auto eph = makeEphemeris(m.orbit, clock, 0.0, kDay_s, m.ellipsoid);
  const GeographicLib::Geocentric& wgs = GeographicLib::Geocentric::WGS84();
  struct P {
    Eigen::Vector3d r, n;
  };
  std::vector<std::vector<P>> pts(targets.size());
  for (size_t k = 0; k < targets.size(); ++k) {
    const auto ll = targets[k].kind == TargetKind::Point ? std::vector<LatLonDeg>{targets[k].point_deg}
                                                         : targets[k].polygon_deg;
    for (const LatLonDeg& p : ll) {
      P q;
      wgs.Forward(p.lat_deg, p.lon_deg, 0.0, q.r.x(), q.r.y(), q.r.z());
      q.n = {std::cos(p.lat_deg * kDeg) * std::cos(p.lon_deg * kDeg),
             std::cos(p.lat_deg * kDeg) * std::sin(p.lon_deg * kDeg), std::sin(p.lat_deg * kDeg)};
      pts[k].push_back(q);
    }
  }
  // UTC -> TAI -> TT with ERFA; the day has no leap second, UT1 = UTC.
  double tai1, tai2, tt1, tt2;
  eraUtctai(epoch.jd1, epoch.jd2, &tai1, &tai2);
  eraTaitt(tai1, tai2, &tt1, &tt2);
  // Whether target k is seen in daylight from the spacecraft at t (R: ECEF from GCRF at t).
  auto inside = [&](size_t k, double t, const Eigen::Matrix3d& R, double& worst) {
    const Eigen::Vector3d r = R * eph->stateAt(t).r_m;
    bool in = true;
    worst = 0.0;
    for (const P& p : pts[k]) {
      const Eigen::Vector3d sight = p.r - r;
      if ((r - p.r).dot(p.n) <= 0.0) in = false;
      worst = std::max(worst, std::acos(-sight.normalized().dot(r.normalized())) / kDeg);
    }
    in = in && worst <= m.spacecraft.max_off_nadir_deg;
    if (!in) return false;
    double pvh[2][3], pvb[2][3];
    eraEpv00(tt1, tt2 + t / 86400.0, pvh, pvb);
    const Eigen::Vector3d sun = R * -Eigen::Vector3d(pvh[0][0], pvh[0][1], pvh[0][2]).normalized();
    for (const P& p : pts[k])
      in = in && std::asin(sun.dot(p.n)) / kDeg >= m.imaging->min_sun_elevation_deg;
    return in;
  };
  auto directR = [&](double t) {
    double rc2t[3][3];
    eraC2t06a(tt1, tt2 + t / 86400.0, epoch.jd1, epoch.jd2 + t / 86400.0, 0.0, 0.0, rc2t);
    Eigen::Matrix3d R;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) R(i, j) = rc2t[i][j];
    return R;
  };
  auto bisect = [&](size_t k, double in_t, double out_t) {
    while (std::abs(out_t - in_t) > 1e-3) {
      const double mid = 0.5 * (in_t + out_t);
      double w;
      (inside(k, mid, directR(mid), w) ? in_t : out_t) = mid;
    }
    return 0.5 * (in_t + out_t);
  };
  std::vector<std::vector<Brute>> out(targets.size());
  std::vector<bool> open(targets.size(), false);
  double rc2i[3][3];
  for (int s = 0; s <= static_cast<int>(kDay_s); ++s) {
    const double d = s / 86400.0;
    if (s % 60 == 0) eraC2i06a(tt1, tt2 + d, rc2i);
    double rpom[3][3], rc2t[3][3];
    eraPom00(0.0, 0.0, eraSp00(tt1, tt2 + d), rpom);
    eraC2tcio(rc2i, eraEra00(epoch.jd1, epoch.jd2 + d), rpom, rc2t);
    Eigen::Matrix3d R;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) R(i, j) = rc2t[i][j];
    const Eigen::Vector3d r = R * eph->stateAt(s).r_m;
    bool sun_known = false;
    Eigen::Vector3d sun;
    for (size_t k = 0; k < targets.size(); ++k) {
      bool in = true;
      double worst = 0.0;
      for (const P& p : pts[k]) {
        const Eigen::Vector3d sight = p.r - r;
        if ((r - p.r).dot(p.n) <= 0.0) in = false;
        worst = std::max(worst, std::acos(-sight.normalized().dot(r.normalized())) / kDeg);
      }
      in = in && worst <= m.spacecraft.max_off_nadir_deg;
      if (in) {
        if (!sun_known) {
          double pvh[2][3], pvb[2][3];
          eraEpv00(tt1, tt2 + d, pvh, pvb);
          sun = R * -Eigen::Vector3d(pvh[0][0], pvh[0][1], pvh[0][2]).normalized();
          sun_known = true;
        }
        for (const P& p : pts[k])
          in = in && std::asin(sun.dot(p.n)) / kDeg >= m.imaging->min_sun_elevation_deg;
      }
      if (in && !open[k]) {
        out[k].push_back({double(s), double(s), worst});
        out[k].back().edge0 = s == 0 ? 0.0 : bisect(k, s, s - 1.0);
      }
      if (in) {
        out[k].back().t1 = s;
        out[k].back().min_off_nadir = std::min(out[k].back().min_off_nadir, worst);
      }
      if (!in && open[k]) out[k].back().edge1 = bisect(k, s - 1.0, s);
      open[k] = in;
    }
  }
  for (size_t k = 0; k < targets.size(); ++k)
    if (open[k]) out[k].back().edge1 = kDay_s;
  return out;
}

TEST(ImagingWindows, MatchABruteForceDayAtOneSecondForPointsAndAnAreaIncludingHighLatitudes) {
  const Mission m = dayMission();
  const std::vector<TargetSpec> targets = dayTargets();
  const auto brute = bruteForce(m, targets);
  const GuidanceEnvironment env(m, 0.0, kDay_s);
  WindowLimits limits;
  limits.max_off_nadir_deg = 55.0;
  limits.min_sun_elevation_deg = 10.0;
  double worst_edge = 0.0;
  size_t total = 0;
  for (size_t k = 0; k < targets.size(); ++k) {
    const TargetSight sight(env.ellipsoid(), targets[k]);
    const auto found = imagingWindows(env, sight, limits, 0.0, kDay_s);
    // Windows too short to hold a whole second may be invisible to the brute force.
    std::vector<ImagingWindow> seen;
    for (const ImagingWindow& w : found)
      if (std::floor(w.t1_s) >= std::ceil(w.t0_s)) seen.push_back(w);
    ASSERT_EQ(seen.size(), brute[k].size()) << targets[k].name;
    for (size_t i = 0; i < seen.size(); ++i) {
      const ImagingWindow& w = seen[i];
      const Brute& b = brute[k][i];
      // The true edge lies within a second outside the first and last samples inside.
      EXPECT_LE(w.t0_s, b.t0 + 0.011) << targets[k].name << " window " << i;
      EXPECT_GT(w.t0_s, b.t0 - 1.0) << targets[k].name << " window " << i;
      EXPECT_GE(w.t1_s, b.t1 - 0.011) << targets[k].name << " window " << i;
      EXPECT_LT(w.t1_s, b.t1 + 1.0) << targets[k].name << " window " << i;
      // Against the brute force's own edges bisected to 1 ms: the root finding's accuracy.
      EXPECT_NEAR(w.t0_s, b.edge0, 0.02) << targets[k].name << " window " << i;
      EXPECT_NEAR(w.t1_s, b.edge1, 0.02) << targets[k].name << " window " << i;
      worst_edge = std::max({worst_edge, std::abs(w.t0_s - b.edge0), std::abs(w.t1_s - b.edge1)});
      // The least off-nadir angle: never above the samples', and close to it.
      EXPECT_LE(w.min_off_nadir_deg, b.min_off_nadir + 1e-9);
      EXPECT_GT(w.min_off_nadir_deg, b.min_off_nadir - 0.05);
      EXPECT_GE(w.t_min_off_nadir_s, w.t0_s);
      EXPECT_LE(w.t_min_off_nadir_s, w.t1_s);
      EXPECT_GE(w.sun_elevation_deg, 9.9);
    }
    total += seen.size();
    std::printf("%-18s %zu windows\n", targets[k].name.c_str(), seen.size());
  }
  std::printf("largest edge difference to the brute force's bisected edges: %.4f s over %zu windows\n", worst_edge, total);
  EXPECT_GT(total, 10u);  // the day has windows to compare
}

}  // namespace
}  // namespace vizir
