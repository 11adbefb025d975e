#include "ui/plots/plots_panel.hpp"

#include <QChart>
#include <QChartView>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QLabel>
#include <QLegendMarker>
#include <QLineSeries>
#include <QPushButton>
#include <QTabWidget>
#include <QValueAxis>
#include <QVBoxLayout>
#include <algorithm>

#include "core/io/atomic_file.hpp"

namespace vizir::ui {
namespace {

// A bound as a dashed horizontal line over [t0, t1] (and its mirror at -value), in the range.
void addBoundLines(QChart* chart, const PlotSeries& s, double t0, double t1, double& lo, double& hi) {
  const double v = s.values.empty() ? NAN : s.values.front();
  if (!std::isfinite(v)) return;
  const QPen pen(QColor(200, 30, 30), 1.5, Qt::DashLine);
  for (double sign : {1.0, -1.0}) {
    if (sign < 0 && !s.mirrored) break;
    auto* line = new QLineSeries(chart);
    line->setName(sign > 0 ? s.name : QString());
    line->setPen(pen);
    line->setProperty("bound", sign * v);
    line->replace(QList<QPointF>{{t0, sign * v}, {t1, sign * v}});
    chart->addSeries(line);
    if (sign < 0) chart->legend()->markers(line).value(0)->setVisible(false);
    lo = std::min(lo, sign * v);
    hi = std::max(hi, sign * v);
  }
}

}  // namespace

PlotsPanel::PlotsPanel(QWidget* parent)
    : QWidget(parent), tabs_(new QTabWidget(this)), title_(new QLabel(this)) {
  setObjectName(QStringLiteral("plotsPanel"));
  title_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  auto* png = new QPushButton(tr("Export PNG…"), this);
  auto* csv = new QPushButton(tr("Export CSV…"), this);
  auto* unzoom = new QPushButton(tr("Reset zoom"), this);
  connect(png, &QPushButton::clicked, this, [this] {
    const QString p = QFileDialog::getSaveFileName(this, tr("Export Plot"), QString(), tr("PNG (*.png)"));
    if (!p.isEmpty()) exportPng(p);
  });
  connect(csv, &QPushButton::clicked, this, [this] {
    const QString p = QFileDialog::getSaveFileName(this, tr("Export Series"), QString(), tr("CSV (*.csv)"));
    if (!p.isEmpty()) exportCsv(p);
  });
  connect(unzoom, &QPushButton::clicked, this, [this] {
    if (auto* v = qobject_cast<QChartView*>(tabs_->currentWidget())) v->chart()->zoomReset();
  });
  auto* bar = new QHBoxLayout;
  bar->addWidget(title_, 1);
  bar->addWidget(unzoom);
  bar->addWidget(png);
  bar->addWidget(csv);
  auto* col = new QVBoxLayout(this);
  col->setContentsMargins(2, 2, 2, 2);
  col->addLayout(bar);
  col->addWidget(tabs_, 1);
  rebuild();
}

void PlotsPanel::setResult(const ComputeResultPtr& r) {
  result_ = r;
  rebuild();
}

void PlotsPanel::setSelectedRoute(int route) {
  selected_ = route;
  if (wantedRoute() != data_.route) rebuild();
}

void PlotsPanel::setTime(double t_s) {
  t_s_ = t_s;
  if (wantedRoute() != data_.route) rebuild();
  else placeMarkers();
}

int PlotsPanel::wantedRoute() const {
  if (!result_) return -1;
  const int n = static_cast<int>(result_->routes.size());
  if (selected_ >= 0 && selected_ < n && result_->routes[selected_].guidance) return selected_;
  const int active = result_->routeAt(t_s_);
  if (active >= 0) return active;
  return data_.route >= 0 && data_.route < n && result_->routes[data_.route].guidance ? data_.route : -1;
}

void PlotsPanel::rebuild() {
  const int keepTab = std::max(0, tabs_->currentIndex());
  while (tabs_->count()) {
    QWidget* w = tabs_->widget(0);
    tabs_->removeTab(0);
    delete w;
  }
  views_.clear();
  markers_.clear();
  data_ = result_ ? samplePlotData(*result_, wantedRoute()) : PlotData{};
  if (data_.route < 0) {
    title_->setText(tr("No computed route at this time: select one, or move the time into a route."));
    return;
  }
  const RouteSpec& spec = result_->mission.routes[data_.route];
  const std::string& simError = result_->routes[data_.route].sim_error;
  title_->setText(tr("Route %1 %2, %3 .. %4 s%5")
                      .arg(data_.route)
                      .arg(QString::fromStdString(spec.name))
                      .arg(data_.t_s.front(), 0, 'f', 1)
                      .arg(data_.t_s.back(), 0, 'f', 1)
                      .arg(simError.empty() ? QString() : QStringLiteral("; ") + QString::fromStdString(simError)));
  title_->setToolTip(title_->text());
  for (const PlotGroup& g : data_.groups) {
    auto* chart = new QChart;
    double lo = 1e300, hi = -1e300;
    for (const PlotSeries& s : g.series) {
      if (s.bound) {
        addBoundLines(chart, s, data_.t_s.front(), data_.t_s.back(), lo, hi);
        continue;
      }
      auto* line = new QLineSeries(chart);
      line->setName(s.name);
      QList<QPointF> pts;
      for (size_t i = 0; i < data_.t_s.size(); ++i) {
        if (!std::isfinite(s.values[i])) continue;  // boresight off the Earth: no point
        pts << QPointF(data_.t_s[i], s.values[i]);
        lo = std::min(lo, s.values[i]);
        hi = std::max(hi, s.values[i]);
      }
      line->replace(pts);
      chart->addSeries(line);
    }
    if (!(hi > lo)) { lo -= 1; hi += 1; }
    auto* marker = new QLineSeries(chart);
    marker->setName(tr("now"));
    marker->setPen(QPen(Qt::darkGray, 1, Qt::DashLine));
    marker->setProperty("lo", lo);
    marker->setProperty("hi", hi);
    chart->addSeries(marker);
    chart->createDefaultAxes();
    // The ranges are the route's span and the curves' extent: the default axes would also take
    // in the (still empty) marker, i.e. t = 0.
    for (QAbstractAxis* a : chart->axes(Qt::Horizontal)) {
      a->setTitleText(tr("t, s"));
      a->setRange(data_.t_s.front(), std::max(data_.t_s.back(), data_.t_s.front() + 1e-3));
    }
    for (QAbstractAxis* a : chart->axes(Qt::Vertical)) {
      a->setTitleText(g.unit);
      const double pad = 0.03 * (hi - lo);
      a->setRange(lo - pad, hi + pad);
    }
    chart->legend()->setAlignment(Qt::AlignBottom);
    chart->setMargins(QMargins(2, 2, 2, 2));
    auto* view = new QChartView(chart);
    view->setRenderHint(QPainter::Antialiasing);
    view->setRubberBand(QChartView::RectangleRubberBand);
    view->setMinimumSize(160, 110);
    tabs_->addTab(view, g.title);
    views_.push_back(view);
    markers_.push_back(marker);
  }
  tabs_->setCurrentIndex(std::min(keepTab, tabs_->count() - 1));
  placeMarkers();
}

void PlotsPanel::placeMarkers() {
  const bool inside = data_.route >= 0 && t_s_ >= data_.t_s.front() && t_s_ <= data_.t_s.back();
  for (QLineSeries* m : markers_) {
    if (!inside) {
      m->clear();
      continue;
    }
    m->replace(QList<QPointF>{{t_s_, m->property("lo").toDouble()}, {t_s_, m->property("hi").toDouble()}});
  }
}

bool PlotsPanel::exportPng(const QString& path) const {
  auto* v = qobject_cast<QChartView*>(tabs_->currentWidget());
  if (!v) return false;
  return v->grab().save(path, "PNG");
}

bool PlotsPanel::exportCsv(const QString& path) const {
  if (data_.route < 0) return false;
  writeFileAtomic(path.toStdString(), data_.toCsv().toStdString());
  return true;
}

}  // namespace vizir::ui
