// Focal-plane heatmap of the residual IMV at the current time: every array drawn where it is
// (z across, x up, mm), as two bands of cells, longitudinal smear above and transverse below,
// green up to 0.3 px, amber to 0.5 px, red beyond (002 §1.2's requirement), with each array's
// worst value, and arrows of the residual image motion (imv_arrows.hpp). Paints an ImvField; the field is recomputed when the time or result changes.
#pragma once

#include <QWidget>

#include "ui/imv/imv_field.hpp"
#include "ui/worker/guidance_worker.hpp"

namespace vizir::ui {

class ImvView : public QWidget {
  Q_OBJECT

 public:
  static constexpr double kGood_px = 0.3;
  static constexpr double kLimit_px = 0.5;
  static constexpr double kArrow_px = 28.0;  ///< the longest residual IMV arrow

  explicit ImvView(QWidget* parent = nullptr);
  const ImvField& field() const { return field_; }
  QSize sizeHint() const override { return {420, 220}; }
  static QColor smearColour(double px);

 public slots:
  void setResult(const vizir::ui::ComputeResultPtr& r);
  void setTime(double t_s);

 protected:
  void paintEvent(QPaintEvent*) override;

 private:
  void recompute();
  ComputeResultPtr result_;
  double t_s_ = 0.0;
  ImvField field_;
};

}  // namespace vizir::ui
