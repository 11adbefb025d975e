#include "ui/panels/route_table.hpp"

#include <QAction>
#include <QHeaderView>
#include <QScrollBar>
#include <QStringList>

#include "ui/util/display_format.hpp"
#include "ui/util/mission_names.hpp"

namespace vizir::ui {

RouteTable::RouteTable(QWidget* parent) : QTreeWidget(parent) {
  setObjectName(QStringLiteral("routeTable"));
  setColumnCount(kColumnCount);
  setHeaderLabels({tr("#"), tr("Name"), tr("Kind"), tr("Law"), tr("Start"), tr("Duration"),
                   tr("Geometry")});
  setRootIsDecorated(false);
  setAlternatingRowColors(true);
  setUniformRowHeights(true);
  setEditTriggers(QAbstractItemView::NoEditTriggers);
  setSelectionBehavior(QAbstractItemView::SelectRows);
  header()->setStretchLastSection(true);
  headerItem()->setTextAlignment(kStart, Qt::AlignRight | Qt::AlignVCenter);
  headerItem()->setTextAlignment(kDuration, Qt::AlignRight | Qt::AlignVCenter);
  // Only the name is editable: by a double-click on it or F2 on the row.
  connect(this, &QTreeWidget::itemDoubleClicked, this, [this](QTreeWidgetItem* it, int column) {
    if (column == kName) editItem(it, kName);
  });
  auto* rename = new QAction(tr("Rename Route"), this);
  rename->setShortcut(QKeySequence(Qt::Key_F2));
  rename->setShortcutContext(Qt::WidgetShortcut);
  connect(rename, &QAction::triggered, this, [this] {
    if (QTreeWidgetItem* it = currentItem()) editItem(it, kName);
  });
  addAction(rename);
  connect(this, &QTreeWidget::itemChanged, this, [this](QTreeWidgetItem* it, int column) {
    if (!filling_ && column == kName) emit renamed(indexOfTopLevelItem(it), it->text(kName).trimmed());
  });
}

QString RouteTable::routeSummary(const RouteSpec& r) {
  const QString dot = QStringLiteral(" · ");
  return routeKindName(r.kind) + dot + lawName(r.law) + dot +
         tr("start %1 s").arg(formatNumber(r.start_s)) + dot +
         (r.duration_s ? tr("duration %1 s").arg(formatNumber(*r.duration_s))
                       : tr("duration from length"));
}

QString RouteTable::geometrySummary(const RouteSpec& r) {
  switch (r.kind) {
    case RouteKind::Track: {
      QString s = tr("roll %1°, pitch %2°").arg(formatNumber(r.start_roll_deg), formatNumber(r.start_pitch_deg));
      if (r.start_yaw_deg) s += tr(", yaw %1°").arg(formatNumber(*r.start_yaw_deg));
      return s;
    }
    case RouteKind::Orthodromic:
    case RouteKind::Curve: {
      if (r.points_deg.empty()) return tr("no points");
      QString s = tr("%1 points, %2 → %3")
                      .arg(r.points_deg.size())
                      .arg(formatLatLon(r.points_deg.front()), formatLatLon(r.points_deg.back()));
      if (r.height_m != 0.0) s += tr(", h %1 m").arg(formatNumber(r.height_m));
      return s;
    }
    case RouteKind::Area:
      return tr("%1 vertices, strip overlap %2").arg(r.polygon_deg.size()).arg(formatNumber(r.strip_overlap));
    case RouteKind::Stereo:
      return tr("target %1, convergence %2°").arg(formatLatLon(r.target_deg), formatNumber(r.convergence_deg));
  }
  return {};
}

void RouteTable::fill(const std::vector<RouteSpec>& routes) {
  filling_ = true;  // no renamed() for the names set here
  clear();
  for (std::size_t i = 0; i < routes.size(); ++i) {
    const RouteSpec& r = routes[i];
    auto* it = new QTreeWidgetItem(this);
    it->setFlags(it->flags() | Qt::ItemIsEditable);
    it->setText(kIndex, QString::number(i));
    it->setText(kName, QString::fromStdString(r.name));
    it->setText(kKind, routeKindName(r.kind));
    it->setText(kLaw, lawName(r.law));
    it->setText(kStart, formatWithUnit(r.start_s, "s"));
    it->setText(kDuration, r.duration_s ? formatWithUnit(*r.duration_s, "s") : tr("from length"));
    it->setText(kGeometry, geometrySummary(r));
    it->setTextAlignment(kStart, Qt::AlignRight | Qt::AlignVCenter);
    it->setTextAlignment(kDuration, Qt::AlignRight | Qt::AlignVCenter);
    QString tip = routeSummary(r);
    QStringList pts;
    for (const auto& p : r.kind == RouteKind::Area ? r.polygon_deg : r.points_deg) pts << formatLatLon(p);
    if (!pts.isEmpty()) tip += QChar('\n') + pts.join(QChar('\n'));
    for (int c = 0; c < kColumnCount; ++c) it->setToolTip(c, tip);
  }
  for (int c = 0; c < kGeometry; ++c) {
    resizeColumnToContents(c);
    setColumnWidth(c, columnWidth(c) + 14);
  }
  setCurrentIndex(QModelIndex());
  filling_ = false;
}

void RouteTable::markVerdicts(const ComputeResult* result) {
  const int n = topLevelItemCount();
  if (!result || static_cast<int>(result->routes.size()) != n) return;
  for (int k = 0; k < n; ++k) {
    const RouteOutcome& o = result->routes[static_cast<size_t>(k)];
    QTreeWidgetItem* it = topLevelItem(k);
    QStringList lines;
    for (const std::string& w : o.warnings) lines << tr("Warning: %1").arg(QString::fromStdString(w));
    if (!o.error.empty()) lines.prepend(tr("No answer: %1").arg(QString::fromStdString(o.error)));
    if (lines.isEmpty()) continue;
    const QColor colour = o.error.empty() ? QColor(0xc0, 0x6a, 0x00) : QColor(0xc0, 0x20, 0x20);
    const QString tip = lines.join(QChar('\n')) + QStringLiteral("\n\n") + it->toolTip(0);
    for (int c = 0; c < kColumnCount; ++c) {
      it->setForeground(c, colour);
      it->setToolTip(c, tip);
    }
    it->setText(kIndex, QString::number(k) + (o.error.empty() ? QStringLiteral(" ⚠") : QStringLiteral(" ✖")));
  }
}

int RouteTable::heightForRows(int rows) const {
  const int rowH = topLevelItemCount() > 0 ? rowHeight(indexFromItem(topLevelItem(0)))
                                           : fontMetrics().height() + 4;
  // The horizontal scroll bar too: the geometry column is often wider than the dock.
  return header()->sizeHint().height() + rows * rowH + 2 * frameWidth() + 2 +
         horizontalScrollBar()->sizeHint().height();
}

}  // namespace vizir::ui
