#include "ui/targets/targets_dock.hpp"

#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QMouseEvent>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QSplitter>
#include <QStyle>
#include <QStyledItemDelegate>
#include <QTableWidget>
#include <QToolButton>
#include <QVBoxLayout>

#include "core/mission/mission_limits.hpp"
#include "core/mission/mission_names.hpp"
#include "core/time/time_scales.hpp"
#include "core/time/utc_time.hpp"
#include "ui/targets/target_verdicts.hpp"
#include "ui/targets/window_bands_delegate.hpp"
#include "ui/util/display_format.hpp"

namespace vizir::ui {
namespace {

/// The priority column's editor: a spin box over the scenario's range.
class PriorityDelegate : public QStyledItemDelegate {
 public:
  using QStyledItemDelegate::QStyledItemDelegate;
  QWidget* createEditor(QWidget* parent, const QStyleOptionViewItem&, const QModelIndex&) const override {
    auto* box = new QSpinBox(parent);
    box->setRange(0, TargetsDockWidget::kMaxPriority);
    return box;
  }
};

QTableWidgetItem* cell(const QString& text, Qt::Alignment align = Qt::AlignLeft | Qt::AlignVCenter) {
  auto* it = new QTableWidgetItem(text);
  it->setFlags(Qt::ItemIsSelectable | Qt::ItemIsEnabled);
  it->setTextAlignment(align);
  return it;
}

QTableWidgetItem* number(double v, int decimals) {
  return cell(QString::number(v, 'f', decimals), Qt::AlignRight | Qt::AlignVCenter);
}

QTableWidgetItem* verdictCell(TargetVerdict v, const QString& text, const QString& detail) {
  QTableWidgetItem* it = cell(text);
  QColor c = verdictColour(v);
  c.setAlpha(110);
  it->setBackground(c);
  it->setToolTip(detail);
  return it;
}

QTableWidget* table(const QStringList& headers, const QString& name, QWidget* parent) {
  auto* t = new QTableWidget(0, headers.size(), parent);
  t->setObjectName(name);
  t->setHorizontalHeaderLabels(headers);
  t->verticalHeader()->hide();
  t->setSelectionBehavior(QAbstractItemView::SelectRows);
  t->setSelectionMode(QAbstractItemView::SingleSelection);
  t->horizontalHeader()->setStretchLastSection(true);
  t->setWordWrap(false);
  return t;
}

QDoubleSpinBox* secondsBox(double value, QWidget* parent) {
  auto* b = new QDoubleSpinBox(parent);
  b->setRange(0.0, kMaxRouteStart_s);
  b->setDecimals(0);
  b->setSuffix(QStringLiteral(" s"));
  b->setValue(value);
  b->setMaximumWidth(b->fontMetrics().horizontalAdvance(QStringLiteral("0000000000 s")) + 30);
  return b;
}

}  // namespace

TargetsDockWidget::TargetsDockWidget(QWidget* parent) : QWidget(parent) {
  load_ = new QPushButton(tr("Load GeoJSON…"), this);
  load_->setObjectName(QStringLiteral("loadTargetsButton"));
  load_->setToolTip(tr("Replace the mission's targets by the points and polygons of a GeoJSON file"));
  // The span of `vizir-cli opportunities` and `plan`: --from 0 --to 86400 by default.
  from_ = secondsBox(0.0, this);
  from_->setObjectName(QStringLiteral("targetsFrom"));
  to_ = secondsBox(86400.0, this);
  to_->setObjectName(QStringLiteral("targetsTo"));
  opportunities_ = new QPushButton(tr("Opportunities"), this);
  opportunities_->setObjectName(QStringLiteral("opportunitiesButton"));
  opportunities_->setToolTip(tr("Every window in which each target can be imaged, with the verdict of "
                                "the route that would image it (as vizir-cli opportunities)"));
  plan_ = new QPushButton(tr("Plan"), this);
  plan_->setObjectName(QStringLiteral("planButton"));
  plan_->setToolTip(tr("Add one route per target that fits, checked by one closed loop (as vizir-cli "
                       "plan); one undo step"));
  cancel_ = new QToolButton(this);
  cancel_->setObjectName(QStringLiteral("cancelTargetsButton"));
  cancel_->setIcon(style()->standardIcon(QStyle::SP_BrowserStop));
  cancel_->setToolTip(tr("Stop the computation"));
  progress_ = new QProgressBar(this);
  progress_->setObjectName(QStringLiteral("targetsProgress"));
  progress_->setRange(0, 1000);
  progress_->setTextVisible(true);
  state_ = new QLabel(this);
  state_->setObjectName(QStringLiteral("targetsState"));

  // Two short rows (the dock is a tab of the results under the map: at 800 px the window leaves
  // it about 440 px): the actions with the progress, then the span and what was computed.
  auto* bar = new QHBoxLayout;
  bar->addWidget(load_);
  bar->addWidget(opportunities_);
  bar->addWidget(plan_);
  bar->addWidget(progress_, 1);
  bar->addWidget(cancel_);
  bar->addStretch(0);
  auto* span = new QHBoxLayout;
  span->addWidget(new QLabel(tr("from"), this));
  span->addWidget(from_);
  span->addWidget(new QLabel(tr("to"), this));
  span->addWidget(to_);
  span->addWidget(state_, 1);
  state_->setMinimumWidth(0);
  state_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);

  targets_ = table({tr("Target"), tr("Kind"), tr("Priority"), tr("Windows"), tr("Status")},
                   QStringLiteral("targetsTable"), this);
  targets_->setItemDelegateForColumn(kPriority, new PriorityDelegate(targets_));
  bands_ = new WindowBandsDelegate(targets_);
  targets_->setItemDelegateForColumn(kWindows, bands_);
  targets_->viewport()->installEventFilter(this);
  targets_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed |
                            QAbstractItemView::SelectedClicked);
  windows_ = table({tr("Target"), tr("Start (UTC)"), tr("End (UTC)"), tr("Duration, s"), tr("Min off-nadir, °"),
                    tr("Sun, °"), tr("Law"), tr("Smear, px"), tr("Verdict")},
                   QStringLiteral("windowsTable"), this);
  windows_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  auto* split = new QSplitter(Qt::Horizontal, this);
  split->addWidget(targets_);
  split->addWidget(windows_);
  split->setStretchFactor(0, 9);
  split->setStretchFactor(1, 11);
  split->setSizes({450, 550});

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addLayout(bar);
  layout->addLayout(span);
  layout->addWidget(split, 1);

  connect(load_, &QPushButton::clicked, this, &TargetsDockWidget::loadRequested);
  connect(opportunities_, &QPushButton::clicked, this,
          [this] { emit opportunitiesRequested(from_->value(), to_->value()); });
  connect(plan_, &QPushButton::clicked, this, [this] { emit planRequested(from_->value(), to_->value()); });
  connect(cancel_, &QToolButton::clicked, this, &TargetsDockWidget::cancelRequested);
  connect(targets_, &QTableWidget::itemChanged, this, [this](QTableWidgetItem* it) {
    if (filling_ || it->column() != kPriority) return;
    const int target = it->row(), priority = it->data(Qt::EditRole).toInt();
    if (target >= static_cast<int>(mission_.targets.size()) || mission_.targets[target].priority == priority) return;
    // After the editor has closed: the command refills this table.
    QMetaObject::invokeMethod(this, [this, target, priority] { emit priorityEdited(target, priority); },
                              Qt::QueuedConnection);
  });
  connect(windows_, &QTableWidget::currentCellChanged, this, [this](int row) {
    if (filling_ || row < 0 || !run_) return;
    const int k = windows_->item(row, kTarget)->data(Qt::UserRole).toInt();
    emit windowSelected(run_->opportunities.at(k).window.t_min_off_nadir_s);
  });
  setBusy(false);
  fillTargets();
}

void TargetsDockWidget::setMission(const Mission& mission) {
  mission_ = mission;
  fillTargets();
  updateButtons();
}

void TargetsDockWidget::setRun(const TargetsRunPtr& run, bool stale) {
  run_ = run;
  stale_ = stale;
  fillTargets();
  fillWindows();
}

void TargetsDockWidget::setBusy(bool busy) {
  busy_ = busy;
  progress_->setVisible(busy);
  cancel_->setVisible(busy);
  if (busy) {
    progress_->setValue(0);
    progress_->setFormat(tr("%p%"));
  }
  updateButtons();
}

void TargetsDockWidget::setProgress(double fraction, const QString& stage) {
  progress_->setValue(static_cast<int>(fraction * 1000.0));
  progress_->setFormat(tr("%1 %p%").arg(stage));
}

void TargetsDockWidget::setTime(double t_s) {
  bands_->setTime(t_s);
  targets_->viewport()->update();
}

bool TargetsDockWidget::eventFilter(QObject* watched, QEvent* event) {
  if (watched == targets_->viewport() && event->type() == QEvent::MouseButtonPress && run_) {
    const QPoint at = static_cast<QMouseEvent*>(event)->position().toPoint();
    const QModelIndex index = targets_->indexAt(at);
    if (index.isValid() && index.column() == kWindows)
      if (const WindowBand* b = bands_->bandAt(index.row(), targets_->visualRect(index), at.x()))
        for (int r = 0; r < windows_->rowCount(); ++r)
          if (windows_->item(r, kTarget)->data(Qt::UserRole).toInt() == b->window) windows_->setCurrentCell(r, 0);
  }
  return QWidget::eventFilter(watched, event);
}

void TargetsDockWidget::updateButtons() {
  const bool any = !mission_.targets.empty();
  opportunities_->setEnabled(any && !busy_);
  plan_->setEnabled(any && !busy_);
  load_->setEnabled(!busy_);
}

void TargetsDockWidget::fillTargets() {
  filling_ = true;
  const int current = targets_->currentRow();
  const std::vector<TargetStatus> status = targetStatuses(run_.get(), mission_.targets.size());
  targets_->setRowCount(static_cast<int>(mission_.targets.size()));
  // Each target's windows for its timeline, the plan's routes under theirs.
  std::vector<std::vector<WindowBand>> bands(mission_.targets.size());
  if (run_ && run_->targets().size() == mission_.targets.size()) {
    for (int i = 0; i < static_cast<int>(run_->opportunities.size()); ++i) {
      const Opportunity& o = run_->opportunities[i];
      bands[o.target].push_back({o.window.t0_s, o.window.t1_s, verdictColour(verdictOf(o.quality.verdict)), i});
    }
    if (run_->plan) {
      const TargetPlan& plan = *run_->plan;
      const size_t n_base = plan.mission.routes.size() - plan.route_targets.size();
      for (size_t j = 0; j < plan.route_targets.size(); ++j)
        for (WindowBand& b : bands[plan.route_targets[j]]) {
          const double start = plan.mission.routes[n_base + j].start_s;
          const Opportunity& o = run_->opportunities[b.window];
          if (start < b.t0_s || start > b.t1_s) continue;
          b.route_t0_s = o.quality.t0_s;
          b.route_t1_s = o.quality.t1_s;
        }
    }
    bands_->setBands(std::move(bands), run_->t0_s, run_->t1_s);
    targets_->horizontalHeaderItem(kWindows)->setText(
        tr("Windows, %1 – %2 s").arg(run_->t0_s, 0, 'f', 0).arg(run_->t1_s, 0, 'f', 0));
  } else {
    bands_->setBands(std::move(bands), 0.0, 1.0);
    targets_->horizontalHeaderItem(kWindows)->setText(tr("Windows"));
  }
  for (int k = 0; k < static_cast<int>(mission_.targets.size()); ++k) {
    const TargetSpec& t = mission_.targets[k];
    targets_->setItem(k, kName, cell(QString::fromStdString(t.name)));
    QTableWidgetItem* kind = cell(t.kind == TargetKind::Point ? tr("point") : tr("area"));
    kind->setToolTip(t.kind == TargetKind::Point
                         ? formatLatLon(t.point_deg)
                         : tr("a polygon of %1 corners, imaged in strips").arg(t.polygon_deg.size()));
    targets_->setItem(k, kKind, kind);
    auto* pr = new QTableWidgetItem;
    pr->setData(Qt::EditRole, t.priority);
    pr->setFlags(Qt::ItemIsSelectable | Qt::ItemIsEnabled | Qt::ItemIsEditable);
    pr->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    pr->setToolTip(tr("Larger first when planning; double-click to change (one undo step)"));
    targets_->setItem(k, kPriority, pr);
    const bool known = k < static_cast<int>(status.size()) && status[k].verdict != TargetVerdict::NotComputed;
    QTableWidgetItem* windows = cell(QString());
    if (known) windows->setToolTip(tr("%n window(s); click one to select it", nullptr, status[k].windows));
    targets_->setItem(k, kWindows, windows);
    targets_->setItem(k, kStatus, known ? verdictCell(status[k].verdict, status[k].text, status[k].detail) : cell(tr("—")));
  }
  targets_->resizeColumnsToContents();
  targets_->horizontalHeader()->setStretchLastSection(true);
  if (current >= 0 && current < targets_->rowCount()) targets_->setCurrentCell(current, 0);
  if (mission_.targets.empty())
    state_->setText(tr("No targets: load a GeoJSON file of points and polygons (properties name, priority)."));
  else if (!run_)
    state_->setText(tr("%1 targets. Opportunities finds their windows in the span; Plan adds routes.")
                        .arg(mission_.targets.size()));
  filling_ = false;
}

void TargetsDockWidget::fillWindows() {
  filling_ = true;
  windows_->clearContents();
  windows_->setRowCount(0);
  if (run_) {
    const std::vector<Opportunity>& ops = run_->opportunities;
    const MissionClock clock(*utcToJulianDate(*parseUtcIso8601(run_->mission.epoch_utc)));
    // "2026-08-28 10:36:57.8" (to 0.1 s; the seconds from the epoch in the tooltip); an end on
    // the start's day without its date.
    auto utc = [&clock](double t) {
      const QString iso = QString::fromStdString(formatUtcIso8601(clock.utc(t)));
      const int dot = iso.indexOf(QLatin1Char('.'));
      return (dot < 0 ? iso.chopped(1) : iso.left(dot + 2)).replace(QLatin1Char('T'), QLatin1Char(' '));
    };
    auto end = [&utc](double t0, double t1) {
      const QString a = utc(t0), b = utc(t1);
      return a.left(10) == b.left(10) ? b.mid(11) : b;
    };
    windows_->setRowCount(static_cast<int>(ops.size()));
    for (int i = 0; i < static_cast<int>(ops.size()); ++i) {
      const Opportunity& o = ops[i];
      const ImagingWindow& w = o.window;
      QTableWidgetItem* name = cell(QString::fromStdString(run_->targets().at(o.target).name));
      name->setData(Qt::UserRole, i);
      windows_->setItem(i, kTarget, name);
      windows_->setItem(i, kStartUtc, cell(utc(w.t0_s)));
      windows_->setItem(i, kEndUtc, cell(end(w.t0_s, w.t1_s)));
      windows_->setItem(i, kDuration, number(w.t1_s - w.t0_s, 1));
      windows_->setItem(i, kOffNadir, number(w.min_off_nadir_deg, 2));
      windows_->setItem(i, kSun, number(w.sun_elevation_deg, 1));
      windows_->setItem(i, kLaw, cell(o.route ? QString::fromLatin1(toString(o.quality.law)) : QString()));
      windows_->setItem(i, kSmear, o.quality.smear_px ? number(*o.quality.smear_px, 3) : cell(QString()));
      QString verdict = QString::fromLatin1(toString(o.quality.verdict));
      if (!o.quality.note.empty()) verdict += QStringLiteral(": ") + QString::fromStdString(o.quality.note);
      windows_->setItem(i, kVerdict, verdictCell(verdictOf(o.quality.verdict), verdict, verdict));
      windows_->item(i, kStartUtc)->setToolTip(tr("%1 s – %2 s from the epoch; least off-nadir at %3 s")
                                                   .arg(w.t0_s, 0, 'f', 2)
                                                   .arg(w.t1_s, 0, 'f', 2)
                                                   .arg(w.t_min_off_nadir_s, 0, 'f', 2));
    }
    windows_->resizeColumnsToContents();
    windows_->horizontalHeader()->setStretchLastSection(true);
    QString text = tr("%1 windows of %2 targets in %3 – %4 s")
                       .arg(ops.size())
                       .arg(run_->targets().size())
                       .arg(run_->t0_s, 0, 'f', 0)
                       .arg(run_->t1_s, 0, 'f', 0);
    if (run_->plan)
      text += tr("; planned %1 of %2").arg(run_->plan->route_targets.size()).arg(run_->targets().size());
    if (stale_) text += tr(" — the mission has changed since: compute again");
    state_->setText(text);
    state_->setToolTip(text);
  }
  filling_ = false;
}

}  // namespace vizir::ui
