// The "Telemetry" dock: telemetry against the plan over time, three Qt Charts (the attitude
// difference angle in body axes, arcsec; the rate difference, deg/s; the position difference, m;
// core/replay/replay_discrepancy.hpp) with a vertical marker at the current time. Points only
// where both the telemetry and the plan are there.
#pragma once

#include <QWidget>
#include <vector>

class QLabel;
class QLineSeries;
class QChartView;

namespace vizir::ui {

class TelemetrySession;

class TelemetryDockWidget : public QWidget {
  Q_OBJECT

 public:
  explicit TelemetryDockWidget(TelemetrySession* session, QWidget* parent = nullptr);

  /// The plotted points, for tests: attitude (arcsec), rate (deg/s), position (m) against t_s,
  /// every run together.
  QList<QPointF> attitudePoints() const { return points(0); }
  QList<QPointF> ratePoints() const { return points(1); }
  QList<QPointF> positionPoints() const { return points(2); }
  /// How many separate lines curve k is drawn as (a stretch without the figure breaks it).
  int runCount(int k) const { return static_cast<int>(runs_[k].size()); }

 public slots:
  void setTime(double t_s);
  /// Re-reads the session's discrepancies.
  void refresh();

 private:
  TelemetrySession* session_;
  QLabel* header_;
  QList<QPointF> points(int k) const;

  std::vector<QLineSeries*> runs_[3];  ///< one series a run of samples that have the figure
  QLineSeries* markers_[3] = {};
  QChartView* views_[3] = {};
  double t_s_ = 0.0;
};

}  // namespace vizir::ui
