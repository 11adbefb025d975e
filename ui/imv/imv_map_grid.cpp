#include "ui/imv/imv_map_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vizir::ui {

double imvMapValue(const ImvMapRow& r, ImvMapQuantity q) {
  if (!r.valid) return std::numeric_limits<double>::quiet_NaN();
  switch (q) {
    case ImvMapQuantity::Longitudinal:
      return 1e3 * std::max(std::abs(r.res_left.vx_m_s), std::abs(r.res_right.vx_m_s));
    case ImvMapQuantity::Transverse:
      return 1e3 * std::max(std::abs(r.res_left.vz_m_s), std::abs(r.res_right.vz_m_s));
    case ImvMapQuantity::Yaw: return r.yaw_deg;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

std::vector<double> ImvMapGrid::values(ImvMapQuantity q) const {
  std::vector<double> v;
  v.reserve(rows.size());
  for (const ImvMapRow& r : rows) v.push_back(imvMapValue(r, q));
  return v;
}

std::vector<bool> ImvMapGrid::valid() const {
  std::vector<bool> v;
  v.reserve(rows.size());
  for (const ImvMapRow& r : rows) v.push_back(r.valid);
  return v;
}

ImvMapGrid makeImvMapGrid(std::vector<ImvMapRow> rows, const ImvMapOptions& o) {
  ImvMapGrid g;
  g.law = o.law;
  g.t_s = o.t_s;
  g.grid_deg = o.grid_deg;
  g.step_deg = o.step_deg;
  g.n = static_cast<int>(std::lround(std::sqrt(static_cast<double>(rows.size()))));
  if (static_cast<size_t>(g.n) * g.n != rows.size()) g.n = 0;
  g.rows = std::move(rows);
  return g;
}

ValueRange clippedRange(const std::vector<double>& values, double upper) {
  std::vector<double> v;
  for (double x : values)
    if (std::isfinite(x)) v.push_back(x);
  if (v.empty()) return {};
  std::sort(v.begin(), v.end());
  const auto rank = [&](double q) {
    const double k = std::ceil(q * static_cast<double>(v.size())) - 1.0;
    return v[static_cast<size_t>(std::clamp(k, 0.0, static_cast<double>(v.size() - 1)))];
  };
  ValueRange r{rank(1.0 - upper), rank(upper)};
  if (!(r.hi > r.lo)) {
    const double d = std::max(1e-9, std::abs(r.lo) * 1e-3);
    r.lo -= d;
    r.hi += d;
  }
  return r;
}

}  // namespace vizir::ui
