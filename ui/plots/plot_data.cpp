#include "ui/plots/plot_data.hpp"

#include <algorithm>
#include <cmath>

#include "core/math/angles.hpp"
#include "ui/plots/sim_plot_data.hpp"

namespace vizir::ui {
QString PlotData::toCsv() const {
  QStringList header{QStringLiteral("t_s")};
  for (const auto& g : groups)
    for (const auto& s : g.series) header << s.name;
  QString out = header.join(QChar(',')) + QChar('\n');
  for (size_t i = 0; i < t_s.size(); ++i) {
    QStringList row{QString::asprintf("%.17g", t_s[i])};
    for (const auto& g : groups)
      for (const auto& s : g.series) row << QString::asprintf("%.17g", s.values[i]);
    out += row.join(QChar(',')) + QChar('\n');
  }
  return out;
}

PlotData samplePlotData(const ComputeResult& result, int route, double step_s) {
  PlotData d;
  if (route < 0 || route >= static_cast<int>(result.routes.size())) return d;
  const RouteOutcome& o = result.routes[route];
  if (!o.guidance) return d;
  d.route = route;
  auto group = [](QString title, QString unit, std::initializer_list<const char*> names) {
    PlotGroup g{std::move(title), std::move(unit), {}};
    for (const char* n : names) g.series.push_back({QString::fromLatin1(n), {}});
    return g;
  };
  d.groups = {group(QStringLiteral("Attitude"), QStringLiteral("deg"), {"roll_deg", "pitch_deg", "yaw_deg"}),
              group(QStringLiteral("Rates"), QStringLiteral("deg/s"), {"w_cam_eci_x_deg_s", "w_cam_eci_y_deg_s", "w_cam_eci_z_deg_s"}),
              group(QStringLiteral("Accelerations"), QStringLiteral("deg/s²"),
                    {"eps_cam_eci_x_deg_s2", "eps_cam_eci_y_deg_s2", "eps_cam_eci_z_deg_s2"}),
              group(QStringLiteral("IMV residuals"), QStringLiteral("mm/s"),
                    {"imv_dvx_centre_mm_s", "imv_vz_centre_mm_s", "imv_dvx_left_mm_s", "imv_vz_left_mm_s",
                     "imv_dvx_right_mm_s", "imv_vz_right_mm_s"})};
  const int n = std::max(1, static_cast<int>(std::ceil((o.t1_s - o.t0_s) / step_s)));
  for (int i = 0; i <= n; ++i) {
    const double t = std::min(o.t1_s, o.t0_s + i * step_s);
    const GuidanceSample s = o.sampleAt(t);
    d.t_s.push_back(t);
    const double v[] = {s.angles.roll_rad * kRadToDeg, s.angles.pitch_rad * kRadToDeg, s.angles.yaw_rad * kRadToDeg,
                        s.w_cam_eci_rad_s.x() * kRadToDeg, s.w_cam_eci_rad_s.y() * kRadToDeg, s.w_cam_eci_rad_s.z() * kRadToDeg,
                        s.eps_cam_eci_rad_s2.x() * kRadToDeg, s.eps_cam_eci_rad_s2.y() * kRadToDeg,
                        s.eps_cam_eci_rad_s2.z() * kRadToDeg,
                        s.residual_centre.vx_m_s * 1e3, s.residual_centre.vz_m_s * 1e3,
                        s.residual_left.vx_m_s * 1e3, s.residual_left.vz_m_s * 1e3,
                        s.residual_right.vx_m_s * 1e3, s.residual_right.vz_m_s * 1e3};
    int k = 0;
    for (auto& g : d.groups)
      for (auto& ser : g.series) ser.values.push_back(v[k++]);
  }
  if (o.simulation) appendSimulationGroups(d, result.mission, *o.simulation);
  return d;
}

}  // namespace vizir::ui
