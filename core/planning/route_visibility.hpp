// When the satellite can see a route being edited: a route's points are seen
// at t when, from the spacecraft at t, each one is above its local horizon (the line of sight
// leaves the ellipsoid's normal side) and within the field of regard (the sight's angle from
// geocentric nadir, the off_nadir of guidance.csv, at most spacecraft.max_off_nadir_deg).
// Windows are found on a grid and their ends refined by bisection; a new route's start snaps
// into the nearest one. Cheap enough for the GUI thread (a few points, ~100 epochs).
#pragma once

#include <optional>
#include <vector>

#include "core/guidance/guidance_environment.hpp"
#include "core/mission/mission.hpp"

namespace vizir {

struct TimeWindow {
  double t0_s = 0.0, t1_s = 0.0;
};

struct PointLook {
  double off_nadir_deg = 180.0;
  bool above_horizon = false;
};

/// How the spacecraft at `sc` sees the point (geodetic degrees, height above the ellipsoid).
PointLook lookAt(const SpacecraftSample& sc, const Ellipsoid& earth, const LatLonDeg& p, double height_m);

/// Every point above the horizon and within max_off_nadir_deg at t (false without points).
bool routeSeenAt(const GuidanceEnvironment& env, const std::vector<LatLonDeg>& points, double height_m,
                 double max_off_nadir_deg, double t_s);

/// The windows of [t0, t1] when routeSeenAt holds: sampled every step, ends to 0.05 s.
std::vector<TimeWindow> visibilityWindows(const GuidanceEnvironment& env, const std::vector<LatLonDeg>& points,
                                          double height_m, double max_off_nadir_deg, double t0_s, double t1_s,
                                          double step_s = 10.0);

/// t when it is inside a window, else the nearest end of the nearest window; nullopt when none.
std::optional<double> snapIntoWindows(const std::vector<TimeWindow>& windows, double t_s);

/// Smallest off-nadir angle of the point over [t0, t1] (every step) while above the horizon;
/// 180 when it never rises.
double minOffNadirDeg(const GuidanceEnvironment& env, const LatLonDeg& p, double height_m, double t0_s,
                      double t1_s, double step_s = 2.0);

}  // namespace vizir
