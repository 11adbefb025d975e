#include "core/opportunity/window_search.hpp"

#include <algorithm>
#include <cmath>

#include "core/earth/constants.hpp"
#include "core/math/minimize_1d.hpp"

namespace vizir {
namespace {

constexpr double kSunStep_s = 10.0;

/// The last instant where `inside` holds between a (inside) and b (outside), or the first
/// instant where it holds between b (outside) and a (inside): bisection to kEdgeTolerance_s.
template <class F>
double edge(const F& inside, double a_in, double b_out) {
  while (std::abs(b_out - a_in) > kEdgeTolerance_s) {
    const double m = 0.5 * (a_in + b_out);
    (inside(m) ? a_in : b_out) = m;
  }
  return a_in;
}

/// The interval around t_in (where `inside` holds) over which it holds, stepping out by `step`
/// and bisecting, clamped to [t0, t1].
template <class F>
std::pair<double, double> around(const F& inside, double t_in, double step, double t0, double t1) {
  double lo = t_in, hi = t_in;
  for (;;) {
    const double next = std::max(t0, lo - step);
    if (!inside(next)) {
      lo = edge(inside, lo, next);
      break;
    }
    lo = next;
    if (lo <= t0) break;
  }
  for (;;) {
    const double next = std::min(t1, hi + step);
    if (!inside(next)) {
      hi = edge(inside, hi, next);
      break;
    }
    hi = next;
    if (hi >= t1) break;
  }
  return {lo, hi};
}

/// Central angle of the field of regard's edge, for the radius r (law of sines in the triangle
/// Earth centre - spacecraft - target, R the local Earth radius; the horizon beyond it).
double reachAngle_rad(double r_m, double R_m, double max_off_nadir_rad) {
  const double s = r_m * std::sin(max_off_nadir_rad) / R_m;
  return s >= 1.0 ? std::acos(R_m / r_m) : std::asin(s) - max_off_nadir_rad;
}

}  // namespace

double searchStep_s(const GuidanceEnvironment& env, double max_off_nadir_deg, double t_s) {
  const SpacecraftSample sc = env.at(t_s);
  const double r = sc.ecef.r_m.norm();
  const double n = sc.eci.v_m_s.norm() / sc.eci.r_m.norm();
  const double lambda = reachAngle_rad(r, env.ellipsoid().b_m(), max_off_nadir_deg * kDegToRad);
  return std::clamp(0.25 * 2.0 * lambda / n, 1.0, 60.0);
}

std::vector<ImagingWindow> imagingWindows(const GuidanceEnvironment& env, const TargetSight& sight,
                                          const WindowLimits& limits, double t0_s, double t1_s) {
  std::vector<ImagingWindow> out;
  if (!(t1_s > t0_s)) return out;
  const double step = searchStep_s(env, limits.max_off_nadir_deg, t0_s);
  auto lambda = [&](double t) { return sight.centralAngle_rad(env.at(t)); };
  auto offNadir = [&](double t) { return sight.worstOffNadirDeg(env.at(t)); };
  auto seen = [&](double t) { return offNadir(t) <= limits.max_off_nadir_deg; };
  auto sunUp = [&](double t) {
    return sight.lowestSunElevationDeg(sunDirectionEcef(env, t)) >= limits.min_sun_elevation_deg;
  };

  // Instants where the target is seen: each pass's closest approach (and an end of the span
  // inside a pass).
  std::vector<double> seeds;
  const int n = std::max(2, static_cast<int>(std::ceil((t1_s - t0_s) / step)));
  std::vector<double> ts(n + 1), ls(n + 1);
  for (int k = 0; k <= n; ++k) {
    ts[k] = std::min(t1_s, t0_s + k * step);
    ls[k] = lambda(ts[k]);
  }
  for (int k = 0; k <= n; ++k) {
    const bool local_min = (k == 0 || ls[k] <= ls[k - 1]) && (k == n || ls[k] <= ls[k + 1]);
    if (!local_min) continue;
    const double a = ts[std::max(0, k - 1)], b = ts[std::min(n, k + 1)];
    const double t_close = brentMinimize(lambda, a, b, kEdgeTolerance_s).x;
    if (seen(t_close)) {
      seeds.push_back(t_close);
      continue;
    }
    // An area's worst point may be seen best a little apart from the centre's closest approach.
    const Minimum1d m = brentMinimize(offNadir, std::max(t0_s, t_close - step),
                                      std::min(t1_s, t_close + step), kEdgeTolerance_s);
    if (m.f <= limits.max_off_nadir_deg) seeds.push_back(m.x);
  }
  if (seen(t0_s)) seeds.push_back(t0_s);
  if (seen(t1_s)) seeds.push_back(t1_s);
  std::sort(seeds.begin(), seeds.end());

  std::vector<std::pair<double, double>> passes;
  for (double s : seeds) {
    if (!passes.empty() && s <= passes.back().second + kEdgeTolerance_s) continue;  // same pass
    passes.push_back(around(seen, s, step, t0_s, t1_s));
  }

  for (const auto& [a, b] : passes) {
    // The Sun's condition inside the pass: sampled, crossings bisected.
    const int m = std::max(1, static_cast<int>(std::ceil((b - a) / kSunStep_s)));
    double prev_t = a;
    bool prev = sunUp(a);
    double open = a;
    std::vector<std::pair<double, double>> lit;
    for (int i = 1; i <= m; ++i) {
      const double t = i == m ? b : a + (b - a) * i / m;
      const bool now = sunUp(t);
      if (now && !prev) open = edge(sunUp, t, prev_t);
      if (!now && prev) lit.emplace_back(open, edge(sunUp, prev_t, t));
      prev = now;
      prev_t = t;
    }
    if (prev) lit.emplace_back(open, b);
    for (const auto& [c, d] : lit) {
      ImagingWindow w;
      w.t0_s = c;
      w.t1_s = d;
      // Brent finds an inner minimum; a window cut by the Sun may have its least angle at an end.
      Minimum1d best = d > c ? brentMinimize(offNadir, c, d, kEdgeTolerance_s) : Minimum1d{c, offNadir(c)};
      for (double end : {c, d})
        if (const double f = offNadir(end); f < best.f) best = {end, f};
      w.min_off_nadir_deg = best.f;
      w.t_min_off_nadir_s = best.x;
      w.sun_elevation_deg = sight.centreSunElevationDeg(sunDirectionEcef(env, 0.5 * (c + d)));
      out.push_back(w);
    }
  }
  return out;
}

}  // namespace vizir
