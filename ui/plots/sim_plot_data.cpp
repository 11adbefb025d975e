#include "ui/plots/sim_plot_data.hpp"

#include <algorithm>
#include <cmath>

#include "core/math/angles.hpp"

namespace vizir::ui {
namespace {

constexpr double kArcsec = kRadToDeg * 3600.0;

PlotSeries bound(const char* name, double value, bool mirrored) {
  PlotSeries s{QString::fromLatin1(name), {}, true, mirrored};
  s.values.push_back(value);  // widened to every time below
  return s;
}

}  // namespace

size_t nearestSimRow(const RouteSimulation& sim, double t_s) {
  const auto& rows = sim.rows;
  const auto it = std::lower_bound(rows.begin(), rows.end(), t_s,
                                   [](const SimRow& r, double t) { return r.actual.t_s < t; });
  if (it == rows.end()) return rows.size() - 1;
  if (it == rows.begin()) return 0;
  const size_t i = static_cast<size_t>(it - rows.begin());
  return t_s - rows[i - 1].actual.t_s <= rows[i].actual.t_s - t_s ? i - 1 : i;
}

void appendSimulationGroups(PlotData& d, const Mission& mission, const RouteSimulation& sim) {
  if (sim.rows.empty() || d.t_s.empty()) return;
  const RouteAnalysis& a = sim.analysis;
  const bool wheels = mission.spacecraft.wheels.has_value();
  const int nWheels = wheels ? static_cast<int>(mission.spacecraft.wheels->axes_body.size()) : 0;

  std::vector<PlotGroup> groups;
  auto series = [](std::initializer_list<const char*> names) {
    std::vector<PlotSeries> out;
    for (const char* n : names) out.push_back({QString::fromLatin1(n), {}});
    return out;
  };
  // Each group's data series, then its bounds; values(row) gives the data series' values.
  PlotGroup torques{QStringLiteral("Torques"), QStringLiteral("N·m"),
                    series({"torque_x_N_m", "torque_y_N_m", "torque_z_N_m"})};
  if (!wheels) torques.series.push_back(bound("torque_limit_N_m", a.torque_limit_N_m, true));
  PlotGroup momentum{QStringLiteral("Wheel momentum"), QStringLiteral("N·m·s"), {}};
  for (int w = 0; w < nWheels; ++w)
    momentum.series.push_back({QStringLiteral("wheel_h_%1_N_m_s").arg(w + 1), {}});
  if (wheels) momentum.series.push_back(bound("max_momentum_N_m_s", mission.spacecraft.wheels->max_momentum_N_m_s, true));
  PlotGroup pointing{QStringLiteral("Pointing error"), QStringLiteral("m"), series({"pointing_error_m"})};
  pointing.series.push_back(bound("estimate_pointing_error_m", a.pointing_error_estimate_m, false));
  PlotGroup imv{QStringLiteral("IMV errors"), QStringLiteral("mm/s"),
                series({"imv_long_error_mm_s", "imv_trans_error_mm_s", "imv_long_error_left_mm_s",
                        "imv_trans_error_left_mm_s", "imv_long_error_right_mm_s", "imv_trans_error_right_mm_s"})};
  imv.series.push_back(bound("estimate_imv_long_error_mm_s", a.imv_error_estimate.longitudinal_m_s * 1e3, true));
  imv.series.push_back(bound("estimate_imv_trans_error_mm_s", a.imv_error_estimate.transverse_m_s * 1e3, true));
  PlotGroup attitude{QStringLiteral("Attitude error"), QStringLiteral("arcsec"), series({"attitude_error_arcsec"})};
  attitude.series.push_back(bound("bound_attitude_error_arcsec", a.bounds.attitudeNorm_rad() * kArcsec, false));
  PlotGroup rate{QStringLiteral("Rate error"), QStringLiteral("deg/s"), series({"rate_error_deg_s"})};
  rate.series.push_back(bound("bound_rate_error_deg_s", a.bounds.rateNorm_rad_s() * kRadToDeg, false));

  for (double t : d.t_s) {
    const SimRow& r = sim.rows[nearestSimRow(sim, t)];
    const ClosedLoopSample& l = r.loop;
    const double tq[] = {l.torque_applied_N_m.x(), l.torque_applied_N_m.y(), l.torque_applied_N_m.z()};
    for (int i = 0; i < 3; ++i) torques.series[i].values.push_back(tq[i]);
    for (int w = 0; w < nWheels; ++w)
      momentum.series[w].values.push_back(w < l.wheel_momentum_N_m_s.size() ? l.wheel_momentum_N_m_s[w] : NAN);
    pointing.series[0].values.push_back(r.pointing_error_m);
    const double e[] = {r.imv_error_centre.vx_m_s, r.imv_error_centre.vz_m_s, r.imv_error_left.vx_m_s,
                        r.imv_error_left.vz_m_s,   r.imv_error_right.vx_m_s, r.imv_error_right.vz_m_s};
    for (int i = 0; i < 6; ++i) imv.series[i].values.push_back(e[i] * 1e3);
    attitude.series[0].values.push_back(l.attitude_error_rad * kArcsec);
    rate.series[0].values.push_back(l.rate_error_rad_s * kRadToDeg);
  }
  for (PlotGroup* g : {&torques, &momentum, &pointing, &imv, &attitude, &rate}) {
    for (PlotSeries& s : g->series)
      if (s.bound) s.values.assign(d.t_s.size(), s.values.front());
    if (g == &momentum && !wheels) continue;
    d.groups.push_back(std::move(*g));
  }
}

}  // namespace vizir::ui
