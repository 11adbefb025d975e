// The "IMV maps" dock: `vizir-cli imv-map`'s pitch/roll maps of seed 002
// figs 5.1-5.10 at the current time, with the guidance's current attitude marked. Controls: the
// law (alignment, optimal), the quantity (longitudinal or transverse residual at the reference
// array's edges, or the yaw), the grid's half-size and step. The map is computed by an
// ImvMapComputer off the GUI thread at the current time (the reference array of the route imaged
// then, else array 0; the step widened to at most kMaxSide samples a side); a new result, a control change, or the time moving more than kRetime_s
// from the map's restarts a debounce timer, and its expiry replaces the computation in progress.
// The cross follows the time at once: the route plan's sample (program angles, deg). A hidden
// view (a dock behind another tab) computes nothing until it is shown.
#pragma once

#include <QTimer>
#include <QWidget>
#include <memory>

#include "ui/imv/imv_map_canvas.hpp"
#include "ui/imv/imv_map_computer.hpp"
#include "ui/worker/guidance_worker.hpp"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QProgressBar;

namespace vizir::ui {

class ImvMapsView : public QWidget {
  Q_OBJECT

 public:
  static constexpr int kDebounce_ms = 250;
  static constexpr double kRetime_s = 2.0;
  static constexpr int kMaxSide = 401;  ///< grid samples a side; the step is widened beyond

  explicit ImvMapsView(QWidget* parent = nullptr);

  ImvMapCanvas* canvas() const { return canvas_; }
  ImvMapComputer* computer() const { return computer_; }
  QComboBox* lawBox() const { return law_; }
  QComboBox* quantityBox() const { return quantity_; }
  QDoubleSpinBox* gridBox() const { return grid_; }
  QDoubleSpinBox* stepBox() const { return step_; }
  QLabel* statusLabel() const { return status_; }
  /// The options of the next (or current) computation at time t.
  ImvMapOptions optionsAt(double t_s) const;

 public slots:
  void setResult(const vizir::ui::ComputeResultPtr& r);
  void setTime(double t_s);
  /// Starts the computation now (the debounce timer's expiry).
  void recompute();

 protected:
  void showEvent(QShowEvent* e) override;

 private:
  void schedule();
  void updateMarker();

  ComputeResultPtr result_;
  double t_s_ = 0.0;
  std::optional<double> mapTime_s_;  ///< the time of the map shown or in progress
  bool stale_ = false;               ///< a computation was due while hidden
  ImvMapCanvas* canvas_;
  ImvMapComputer* computer_;
  QComboBox* law_;
  QComboBox* quantity_;
  QDoubleSpinBox* grid_;
  QDoubleSpinBox* step_;
  QProgressBar* progress_;
  QLabel* status_;
  QTimer debounce_;
};

}  // namespace vizir::ui
