#include "ui/telemetry/telemetry_dock.hpp"

#include <QChart>
#include <QChartView>
#include <QFileInfo>
#include <QLabel>
#include <QLineSeries>
#include <QValueAxis>
#include <QHBoxLayout>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "core/earth/constants.hpp"
#include "ui/telemetry/telemetry_session.hpp"

namespace vizir::ui {
namespace {

constexpr double kArcsecPerRad = 180.0 * 3600.0 / kPi;
constexpr double kDegPerRad = 180.0 / kPi;

}  // namespace

TelemetryDockWidget::TelemetryDockWidget(TelemetrySession* session, QWidget* parent)
    : QWidget(parent), session_(session), header_(new QLabel(this)) {
  setObjectName(QStringLiteral("telemetryDockWidget"));
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addWidget(header_);
  // The three charts side by side: the dock runs along the window's bottom, wide and short, and
  // Qt Charts elides every tick label of a chart shorter than about 200 px.
  auto* row = new QHBoxLayout;
  layout->addLayout(row, 1);
  const QString titles[3] = {tr("Attitude difference, arcsec"), tr("Rate difference, deg/s"),
                             tr("Position difference, m")};
  for (int k = 0; k < 3; ++k) {
    auto* chart = new QChart;
    chart->setTitle(titles[k]);
    chart->legend()->hide();
    chart->setMargins(QMargins(2, 2, 2, 2));
    markers_[k] = new QLineSeries(chart);
    markers_[k]->setPen(QPen(Qt::red, 1.5));
    chart->addSeries(markers_[k]);
    auto* x = new QValueAxis(chart);
    auto* y = new QValueAxis(chart);
    x->setTitleText(tr("t, s"));
    // Small type: three charts share the dock's height, and Qt Charts elides labels it cannot fit.
    QFont small = font();
    small.setPointSizeF(std::max(6.0, small.pointSizeF() * 0.8));
    for (QValueAxis* a : {x, y}) {
      a->setLabelsFont(small);
      a->setTitleFont(small);
    }
    chart->setTitleFont(small);
    chart->addAxis(x, Qt::AlignBottom);
    chart->addAxis(y, Qt::AlignLeft);
    markers_[k]->attachAxis(x);
    markers_[k]->attachAxis(y);
    views_[k] = new QChartView(chart, this);
    views_[k]->setRenderHint(QPainter::Antialiasing);
    views_[k]->setMinimumSize(240, 200);
    row->addWidget(views_[k], 1);
  }
  connect(session_, &TelemetrySession::loaded, this, &TelemetryDockWidget::refresh);
  refresh();
}

QList<QPointF> TelemetryDockWidget::points(int k) const {
  QList<QPointF> all;
  for (const QLineSeries* s : runs_[k]) all.append(s->points());
  return all;
}

void TelemetryDockWidget::refresh() {
  // One line a run: where the telemetry has a gap or the plan no guidance, the curve breaks
  // (nothing is drawn across what was not measured).
  std::vector<QList<QPointF>> pts[3];
  bool open[3] = {false, false, false};
  auto add = [&](int k, bool has, double t, double y) {
    if (!has) {
      open[k] = false;
      return;
    }
    if (!open[k]) pts[k].emplace_back();
    open[k] = true;
    pts[k].back().append({t, y});
  };
  for (const Discrepancy& d : session_->discrepancies()) {
    add(0, d.has_attitude, d.t_s, d.attitude_angle_rad * kArcsecPerRad);
    add(1, d.has_attitude, d.t_s, d.rate_difference_rad_s * kDegPerRad);
    add(2, d.has_position, d.t_s, d.position_difference_m);
  }
  header_->setText(session_->isLoaded()
                       ? tr("%1: telemetry minus the plan's guidance").arg(QFileInfo(session_->path()).fileName())
                       : tr("No telemetry (File > Open Telemetry…)"));
  for (int k = 0; k < 3; ++k) {
    QChart* chart = views_[k]->chart();
    for (QLineSeries* s : runs_[k]) chart->removeSeries(s), delete s;
    runs_[k].clear();
    const auto axes = chart->axes();
    for (const QList<QPointF>& run : pts[k]) {
      auto* s = new QLineSeries(chart);
      s->setPen(QPen(QColor(32, 159, 223), 1.5));
      s->replace(run);
      chart->addSeries(s);
      for (QAbstractAxis* a : axes) s->attachAxis(a);
      runs_[k].push_back(s);
    }
    double t0 = 0, t1 = 1, y1 = 0;  // the y range fits the curve (rates are ~1e-3 deg/s)
    if (session_->isLoaded()) {
      t0 = session_->replay()->t0_s();
      t1 = std::max(session_->replay()->t1_s(), t0 + 1e-3);
    }
    for (const QList<QPointF>& run : pts[k])
      for (const QPointF& p : run) y1 = std::max(y1, p.y());
    for (QAbstractAxis* a : axes) {
      auto* v = static_cast<QValueAxis*>(a);
      if (a->orientation() == Qt::Horizontal) v->setRange(t0, t1);
      else v->setRange(0.0, y1 > 0.0 ? y1 * 1.05 : 1.0);
    }
  }
  setTime(t_s_);
}

void TelemetryDockWidget::setTime(double t_s) {
  t_s_ = t_s;
  for (int k = 0; k < 3; ++k) {
    double top = 1.0;
    for (QAbstractAxis* a : views_[k]->chart()->axes(Qt::Vertical)) top = static_cast<QValueAxis*>(a)->max();
    markers_[k]->replace(QList<QPointF>{{t_s, 0.0}, {t_s, top}});
  }
}

}  // namespace vizir::ui
