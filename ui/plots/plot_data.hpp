// The published quantities of one computed route as time series for the plots and their CSV
// export, sampled from the plan (GuidancePlan::sample, the guidance.csv row): program angles
// (002 §3.1, camera relative to the orbital frame), the camera's rate and acceleration relative to ECI (camera axes) and the
// reference array's residual IMV at its centre and edges.
#pragma once

#include <QString>
#include <QStringList>
#include <vector>

#include "ui/worker/mission_computation.hpp"

namespace vizir::ui {

struct PlotSeries {
  QString name;  ///< "w_cam_eci_x_deg_s": frame and unit in the name, as in guidance.csv / sim.csv
  std::vector<double> values;
  bool bound = false;     ///< an analytic bound or a limit: constant, drawn as a horizontal line
  bool mirrored = false;  ///< a bound on |value|: drawn at +value and -value
};

struct PlotGroup {
  QString title;  ///< "Attitude", "Rates", ...
  QString unit;   ///< axis label
  std::vector<PlotSeries> series;
};

struct PlotData {
  int route = -1;
  std::vector<double> t_s;
  /// Attitude, rates, accelerations, IMV residuals; then, when the closed loop was simulated
  /// (sim_plot_data.hpp), torques, wheel momentum, pointing error, IMV errors, attitude and rate
  /// errors with their bounds.
  std::vector<PlotGroup> groups;

  /// t_s then every series of every group, one row a sample, %.17g.
  QString toCsv() const;
};

constexpr double kPlotStep_s = 0.5;

/// Samples route `route` of the result; empty (route -1) when it has no guidance.
PlotData samplePlotData(const ComputeResult& result, int route, double step_s = kPlotStep_s);

}  // namespace vizir::ui
