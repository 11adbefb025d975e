// The "Telemetry" dock: telemetry against the plan over time, three Qt Charts (the attitude
// difference angle in body axes, arcsec; the rate difference, deg/s; the position difference, m;
// core/telemetry/replay_discrepancy.hpp) with a vertical marker at the current time. Points only
// where both the telemetry and the plan are there.
#pragma once

#include <QWidget>

class QLabel;
class QLineSeries;
class QChartView;

namespace vizir::ui {

class TelemetrySession;

class TelemetryDockWidget : public QWidget {
  Q_OBJECT

 public:
  explicit TelemetryDockWidget(TelemetrySession* session, QWidget* parent = nullptr);

  /// The curves, for tests: attitude (arcsec), rate (deg/s), position (m) against t_s.
  QLineSeries* attitudeSeries() const { return curves_[0]; }
  QLineSeries* rateSeries() const { return curves_[1]; }
  QLineSeries* positionSeries() const { return curves_[2]; }

 public slots:
  void setTime(double t_s);
  /// Re-reads the session's discrepancies.
  void refresh();

 private:
  TelemetrySession* session_;
  QLabel* header_;
  QLineSeries* curves_[3] = {};
  QLineSeries* markers_[3] = {};
  QChartView* views_[3] = {};
  double t_s_ = 0.0;
};

}  // namespace vizir::ui
