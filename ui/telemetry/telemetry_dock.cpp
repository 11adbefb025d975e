#include "ui/telemetry/telemetry_dock.hpp"

#include <QChart>
#include <QChartView>
#include <QFileInfo>
#include <QLabel>
#include <QLineSeries>
#include <QValueAxis>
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
  const QString titles[3] = {tr("Attitude difference, arcsec"), tr("Rate difference, deg/s"),
                             tr("Position difference, m")};
  for (int k = 0; k < 3; ++k) {
    auto* chart = new QChart;
    chart->setTitle(titles[k]);
    chart->legend()->hide();
    chart->setMargins(QMargins(2, 2, 2, 2));
    curves_[k] = new QLineSeries(chart);
    markers_[k] = new QLineSeries(chart);
    markers_[k]->setPen(QPen(Qt::red, 1.5));
    chart->addSeries(curves_[k]);
    chart->addSeries(markers_[k]);
    auto* x = new QValueAxis(chart);
    auto* y = new QValueAxis(chart);
    x->setTitleText(tr("t, s"));
    chart->addAxis(x, Qt::AlignBottom);
    chart->addAxis(y, Qt::AlignLeft);
    for (QLineSeries* s : {curves_[k], markers_[k]}) {
      s->attachAxis(x);
      s->attachAxis(y);
    }
    views_[k] = new QChartView(chart, this);
    views_[k]->setRenderHint(QPainter::Antialiasing);
    views_[k]->setMinimumHeight(120);
    layout->addWidget(views_[k], 1);
  }
  connect(session_, &TelemetrySession::loaded, this, &TelemetryDockWidget::refresh);
  refresh();
}

void TelemetryDockWidget::refresh() {
  QList<QPointF> pts[3];
  for (const Discrepancy& d : session_->discrepancies()) {
    if (d.has_attitude) {
      pts[0].append({d.t_s, d.attitude_angle_rad * kArcsecPerRad});
      pts[1].append({d.t_s, d.rate_difference_rad_s * kDegPerRad});
    }
    if (d.has_position) pts[2].append({d.t_s, d.position_difference_m});
  }
  header_->setText(session_->isLoaded()
                       ? tr("%1: telemetry minus the plan's guidance").arg(QFileInfo(session_->path()).fileName())
                       : tr("No telemetry (File > Open Telemetry…)"));
  for (int k = 0; k < 3; ++k) {
    curves_[k]->replace(pts[k]);
    double t0 = 0, t1 = 1, y1 = 1;
    if (session_->isLoaded()) {
      t0 = session_->replay()->t0_s();
      t1 = std::max(session_->replay()->t1_s(), t0 + 1e-3);
    }
    for (const QPointF& p : pts[k]) y1 = std::max(y1, p.y());
    const auto axes = views_[k]->chart()->axes();
    for (QAbstractAxis* a : axes) {
      auto* v = static_cast<QValueAxis*>(a);
      if (a->orientation() == Qt::Horizontal) v->setRange(t0, t1);
      else v->setRange(0.0, y1 * 1.05);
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
