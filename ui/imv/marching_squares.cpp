#include "ui/imv/marching_squares.hpp"

#include <cmath>

namespace vizir::ui {
namespace {

/// Where the level crosses the edge from corner p (value u) to corner q (value w).
GridPoint cross(GridPoint p, double u, GridPoint q, double w, double level) {
  const double t = u == w ? 0.5 : (level - u) / (w - u);
  return {p.x + t * (q.x - p.x), p.y + t * (q.y - p.y)};
}

}  // namespace

std::vector<IsoSegment> marchingSquares(const std::vector<double>& values, int nx, int ny,
                                        double level, const std::vector<bool>& valid) {
  std::vector<IsoSegment> out;
  if (nx < 2 || ny < 2 || values.size() != static_cast<size_t>(nx) * ny) return out;
  const bool checkValid = valid.size() == values.size();
  auto at = [&](int i, int j) { return values[static_cast<size_t>(j) * nx + i]; };
  auto ok = [&](int i, int j) {
    return (!checkValid || valid[static_cast<size_t>(j) * nx + i]) && std::isfinite(at(i, j));
  };
  for (int j = 0; j + 1 < ny; ++j)
    for (int i = 0; i + 1 < nx; ++i) {
      if (!ok(i, j) || !ok(i + 1, j) || !ok(i + 1, j + 1) || !ok(i, j + 1)) continue;
      // Corners counter-clockwise from (i, j): 0 (i, j), 1 (i+1, j), 2 (i+1, j+1), 3 (i, j+1).
      const GridPoint c[4] = {{double(i), double(j)}, {i + 1.0, double(j)}, {i + 1.0, j + 1.0},
                              {double(i), j + 1.0}};
      const double v[4] = {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)};
      int code = 0;
      for (int k = 0; k < 4; ++k)
        if (v[k] >= level) code |= 1 << k;
      if (code == 0 || code == 15) continue;
      // Edge k joins corners k and k+1.
      auto edge = [&](int k) { return cross(c[k], v[k], c[(k + 1) % 4], v[(k + 1) % 4], level); };
      // The edges an iso-line crosses are those whose corners differ; 2 or (saddle) 4.
      int crossed[4], n = 0;
      for (int k = 0; k < 4; ++k)
        if (((code >> k) & 1) != ((code >> ((k + 1) % 4)) & 1)) crossed[n++] = k;
      if (n == 2) {
        out.push_back({edge(crossed[0]), edge(crossed[1])});
        continue;
      }
      // Saddle: corners 0 and 2 on one side, 1 and 3 on the other. When the centre is on corner
      // 0's side the lines separate corners 1 and 3 (edges 0-1 and 2-3), else corners 0 and 2.
      const bool centreHigh = (v[0] + v[1] + v[2] + v[3]) / 4.0 >= level;
      const bool corner0High = code & 1;
      if (centreHigh == corner0High) {
        out.push_back({edge(0), edge(1)});
        out.push_back({edge(2), edge(3)});
      } else {
        out.push_back({edge(3), edge(0)});
        out.push_back({edge(1), edge(2)});
      }
    }
  return out;
}

std::vector<double> niceLevels(double lo, double hi, int count) {
  std::vector<double> out;
  if (!(hi > lo) || count < 1 || !std::isfinite(lo) || !std::isfinite(hi)) return out;
  const double raw = (hi - lo) / (count + 1);
  const int e = static_cast<int>(std::floor(std::log10(raw)));
  const double p = std::pow(10.0, std::abs(e));
  auto scaled = [&](double x) { return e < 0 ? x / p : x * p; };  // exact for small integers x
  double m = 10.0;
  for (double c : {1.0, 2.0, 5.0})
    if (scaled(c) >= raw) {
      m = c;
      break;
    }
  const double step = scaled(m);
  for (double k = std::floor(lo / step); scaled(k * m) < hi; k += 1.0) {
    const double r = scaled(k * m);  // 0.6, not 3 x 0.2 = 0.6000000000000001
    if (r > lo) out.push_back(r);
  }
  return out;
}

}  // namespace vizir::ui
