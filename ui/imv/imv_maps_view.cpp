#include "ui/imv/imv_maps_view.hpp"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "core/earth/constants.hpp"

namespace vizir::ui {

ImvMapsView::ImvMapsView(QWidget* parent)
    : QWidget(parent),
      canvas_(new ImvMapCanvas(this)),
      computer_(new ImvMapComputer(this)),
      law_(new QComboBox(this)),
      quantity_(new QComboBox(this)),
      grid_(new QDoubleSpinBox(this)),
      step_(new QDoubleSpinBox(this)),
      progress_(new QProgressBar(this)),
      status_(new QLabel(this)) {
  setObjectName(QStringLiteral("imvMapsView"));
  law_->addItem(tr("Optimal"), static_cast<int>(MapLaw::Optimal));
  law_->addItem(tr("Alignment"), static_cast<int>(MapLaw::Alignment));
  law_->setToolTip(tr("Optimal: the exact optimum of 002 eq 5.1; alignment: yaw of eq 3.22, rate of eq 4.5"));
  quantity_->addItem(tr("Transverse"), static_cast<int>(ImvMapQuantity::Transverse));
  quantity_->addItem(tr("Longitudinal"), static_cast<int>(ImvMapQuantity::Longitudinal));
  quantity_->addItem(tr("Yaw"), static_cast<int>(ImvMapQuantity::Yaw));
  quantity_->setToolTip(tr("Residual IMV at the reference array's edges (the larger end), or the law's yaw"));
  grid_->setRange(1.0, 89.0);
  grid_->setValue(60.0);
  grid_->setSuffix(QStringLiteral("°"));
  grid_->setToolTip(tr("Half-size of the pitch/roll grid"));
  step_->setRange(0.1, 30.0);
  step_->setSingleStep(0.5);
  step_->setValue(2.0);
  step_->setSuffix(QStringLiteral("°"));
  step_->setToolTip(tr("Step of the grid"));
  progress_->setRange(0, 1000);
  progress_->setMaximumWidth(120);
  progress_->hide();
  status_->setObjectName(QStringLiteral("imvMapsStatus"));

  auto* controls = new QHBoxLayout;
  controls->addWidget(law_);
  controls->addWidget(quantity_);
  controls->addWidget(new QLabel(tr("±"), this));
  controls->addWidget(grid_);
  controls->addWidget(new QLabel(tr("step"), this));
  controls->addWidget(step_);
  controls->addStretch(1);
  // The status wraps and the progress bar sits beside it, not in the controls' row: neither
  // widens the dock's minimum while a map is computed (it shares a tab group under the map).
  status_->setWordWrap(true);
  auto* statusRow = new QHBoxLayout;
  statusRow->addWidget(status_, 1);
  statusRow->addWidget(progress_);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addLayout(controls);
  layout->addWidget(canvas_, 1);
  layout->addLayout(statusRow);
  canvas_->setMessage(tr("No computed mission yet"));

  debounce_.setSingleShot(true);
  debounce_.setInterval(kDebounce_ms);
  connect(&debounce_, &QTimer::timeout, this, &ImvMapsView::recompute);
  connect(law_, &QComboBox::currentIndexChanged, this, &ImvMapsView::schedule);
  connect(grid_, &QDoubleSpinBox::valueChanged, this, &ImvMapsView::schedule);
  connect(step_, &QDoubleSpinBox::valueChanged, this, &ImvMapsView::schedule);
  connect(quantity_, &QComboBox::currentIndexChanged, this, [this] {
    canvas_->setQuantity(static_cast<ImvMapQuantity>(quantity_->currentData().toInt()));
  });
  connect(computer_, &ImvMapComputer::busyChanged, progress_, &QWidget::setVisible);
  connect(computer_, &ImvMapComputer::progressed, this,
          [this](quint64, double f) { progress_->setValue(static_cast<int>(f * 1000)); });
  connect(computer_, &ImvMapComputer::computed, this,
          [this](quint64, std::shared_ptr<const ImvMapGrid> g) {
            status_->setText(tr("%1 x %1 points at t = %2 s; white cross: the guidance's attitude now")
                                 .arg(g->n).arg(g->t_s, 0, 'f', 1));
            canvas_->setGrid(std::move(g));
          });
  connect(computer_, &ImvMapComputer::failed, this, [this](quint64, const QString& m) {
    status_->setText(tr("IMV map failed: %1").arg(m));
    canvas_->setGrid(nullptr);
    canvas_->setMessage(m);
  });
}

ImvMapOptions ImvMapsView::optionsAt(double t_s) const {
  ImvMapOptions o;
  o.law = static_cast<MapLaw>(law_->currentData().toInt());
  o.grid_deg = grid_->value();
  // At most kMaxSide points a side (each row of the map is ~200 bytes).
  o.step_deg = std::min(std::max(step_->value(), 2.0 * o.grid_deg / (kMaxSide - 1)), o.grid_deg);
  o.t_s = result_ ? std::clamp(t_s, result_->span_t0_s, result_->span_t1_s) : t_s;
  if (result_) {
    const int k = result_->routeAt(t_s);
    if (k >= 0) o.reference_array = result_->mission.routes[static_cast<size_t>(k)].reference_array;
  }
  return o;
}

void ImvMapsView::setResult(const ComputeResultPtr& r) {
  result_ = r;
  updateMarker();
  schedule();
}

void ImvMapsView::setTime(double t_s) {
  t_s_ = t_s;
  updateMarker();
  if (!mapTime_s_ || std::abs(t_s - *mapTime_s_) > kRetime_s) schedule();
}

void ImvMapsView::schedule() { debounce_.start(); }

void ImvMapsView::showEvent(QShowEvent* e) {
  QWidget::showEvent(e);
  if (stale_) schedule();
}

void ImvMapsView::recompute() {
  debounce_.stop();
  stale_ = !isVisible();
  if (stale_) return;
  if (!result_ || !result_->environment) {
    computer_->cancel();
    mapTime_s_.reset();
    canvas_->setGrid(nullptr);
    canvas_->setMessage(result_ ? tr("The orbit is not valid: no IMV map") : tr("No computed mission yet"));
    return;
  }
  const ImvMapOptions o = optionsAt(t_s_);
  mapTime_s_ = t_s_;
  status_->setText(tr("Computing the %1 x %1 map at t = %2 s…")
                       .arg(static_cast<int>(std::floor(2.0 * o.grid_deg / o.step_deg + 1e-9)) + 1)
                       .arg(o.t_s, 0, 'f', 1));
  computer_->request(result_, o);
}

void ImvMapsView::updateMarker() {
  const int k = result_ ? result_->routeAt(t_s_) : -1;
  if (k < 0) {
    canvas_->setMarker(std::nullopt);
    return;
  }
  const RouteOutcome& o = result_->routes[static_cast<size_t>(k)];
  const GuidanceSample s = o.sampleAt(t_s_);
  canvas_->setMarker(std::pair{s.angles.pitch_rad * kRadToDeg, s.angles.roll_rad * kRadToDeg});
}

}  // namespace vizir::ui
