// Plots of one route (the selected one, else the one active now): attitude angles, rates,
// accelerations and IMV residuals of the guidance, then the closed loop's torques, wheel
// momentum, pointing, IMV, attitude and rate errors with the analytic bounds as dashed red
// horizontal lines (sim_plot_data.hpp), one Qt Charts tab each, with a marker at the current time;
// drag a rectangle to zoom, right click to zoom out, "Reset zoom" to unzoom; export the shown tab as PNG
// and all series as CSV.
#pragma once

#include <QWidget>
#include <vector>

#include "ui/plots/plot_data.hpp"
#include "ui/worker/guidance_worker.hpp"

class QChartView;
class QLabel;
class QLineSeries;
class QTabWidget;

namespace vizir::ui {

class PlotsPanel : public QWidget {
  Q_OBJECT

 public:
  explicit PlotsPanel(QWidget* parent = nullptr);

  const PlotData& data() const { return data_; }
  QTabWidget* tabs() const { return tabs_; }
  bool exportPng(const QString& path) const;
  bool exportCsv(const QString& path) const;

 public slots:
  void setResult(const vizir::ui::ComputeResultPtr& r);
  void setSelectedRoute(int route);
  void setTime(double t_s);

 private:
  void rebuild();
  void placeMarkers();
  int wantedRoute() const;

  ComputeResultPtr result_;
  int selected_ = -1;
  double t_s_ = 0.0;
  PlotData data_;
  QTabWidget* tabs_;
  QLabel* title_;
  std::vector<QChartView*> views_;
  std::vector<QLineSeries*> markers_;
};

}  // namespace vizir::ui
