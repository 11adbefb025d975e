#include "ui/panels/mission_summary_panel.hpp"

#include <QFont>
#include <QResizeEvent>
#include <algorithm>
#include <QLabel>
#include <QSplitter>
#include <QVBoxLayout>

#include "ui/document/commands/edit_route_command.hpp"
#include "ui/document/mission_document.hpp"
#include "ui/panels/mission_parameters_tree.hpp"
#include "ui/panels/route_table.hpp"
#include "ui/util/mission_names.hpp"

namespace vizir::ui {

namespace {

constexpr int kMinRouteRows = 8;

QLabel* heading(const QString& text, double scale, QWidget* parent) {
  auto* l = new QLabel(text, parent);
  QFont f = l->font();
  f.setPointSizeF(f.pointSizeF() * scale);
  f.setBold(true);
  l->setFont(f);
  return l;
}

QWidget* titled(QLabel* label, QWidget* content, QWidget* parent) {
  auto* box = new QWidget(parent);
  auto* v = new QVBoxLayout(box);
  v->setContentsMargins(0, 4, 0, 0);
  v->setSpacing(4);
  v->addWidget(label);
  v->addWidget(content);
  return box;
}

}  // namespace

MissionSummaryPanel::MissionSummaryPanel(MissionDocument* doc, QWidget* parent)
    : QWidget(parent),
      doc_(doc),
      title_(heading(QString(), 1.3, this)),
      subtitle_(new QLabel(this)),
      routesLabel_(heading(QString(), 1.0, this)),
      routes_(new RouteTable(this)),
      params_(new MissionParametersTree(this)),
      splitter_(new QSplitter(Qt::Vertical, this)) {
  setObjectName(QStringLiteral("missionSummaryPanel"));
  subtitle_->setObjectName(QStringLiteral("missionSubtitle"));
  subtitle_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  subtitle_->setWordWrap(true);  // the long line must not set the dock's minimum width
  QPalette pal = subtitle_->palette();
  pal.setColor(QPalette::WindowText, pal.color(QPalette::PlaceholderText));
  subtitle_->setPalette(pal);

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(10, 8, 10, 6);
  layout->setSpacing(2);
  layout->addWidget(title_);
  layout->addWidget(subtitle_);
  splitter_->setChildrenCollapsible(false);
  splitter_->addWidget(titled(routesLabel_, routes_, splitter_));
  splitter_->addWidget(titled(heading(tr("Parameters"), 1.0, this), params_, splitter_));
  splitter_->setStretchFactor(0, 2);
  splitter_->setStretchFactor(1, 3);
  layout->addWidget(splitter_, 1);
  connect(splitter_, &QSplitter::splitterMoved, this, [this] { userSized_ = true; });

  connect(routes_, &RouteTable::renamed, this, [this](int route, const QString& name) {
    if (route < 0 || route >= static_cast<int>(doc_->mission().routes.size())) return;
    RouteSpec r = doc_->mission().routes[route];
    if (r.name == name.toStdString()) return;
    r.name = name.toStdString();
    doc_->undoStack()->push(new EditRouteCommand(doc_, route, r));
  });
  connect(doc_, &MissionDocument::missionChanged, this, &MissionSummaryPanel::refresh);
  connect(doc_, &MissionDocument::pathChanged, this, &MissionSummaryPanel::refresh);
  refresh();
}

void MissionSummaryPanel::refresh() {
  const Mission& m = doc_->mission();
  title_->setText(doc_->displayName());
  const QString routes =
      m.routes.size() == 1 ? tr("1 route") : tr("%1 routes").arg(m.routes.size());
  subtitle_->setText(tr("Epoch %1 UTC · %2 orbit · %3 Earth · %4")
                         .arg(QString::fromStdString(m.epoch_utc), orbitKindName(m.orbit.kind),
                              ellipsoidName(m.ellipsoid).toUpper(), routes));
  routesLabel_->setText(tr("Routes (%1)").arg(m.routes.size()));
  routes_->fill(m.routes);
  if (result_ && result_->mission.routes.size() == m.routes.size()) routes_->markVerdicts(result_.get());
  params_->fill(m);
  fitRoutes();
}

void MissionSummaryPanel::setResult(const ComputeResultPtr& r) {
  result_ = r;
  refresh();
}

void MissionSummaryPanel::fitRoutes() {
  // The routes get the room their rows need and one more for the next route drawn, at least
  // 8 (a day's plan grows), at most 60 % of the panel; the parameters tree the rest.
  const int total = std::max(
      200, height() - title_->sizeHint().height() - subtitle_->sizeHint().height() - 20);
  const std::size_t n = doc_->mission().routes.size();
  const int label = routesLabel_->sizeHint().height() + 8;
  const int want = std::min(label + routes_->heightForRows(std::max<int>(kMinRouteRows, int(n) + 1)),
                            total * 3 / 5);
  splitter_->setSizes({want, std::max(total - want, 100)});
}

void MissionSummaryPanel::resizeEvent(QResizeEvent* e) {
  QWidget::resizeEvent(e);
  if (!userSized_) fitRoutes();
}

}  // namespace vizir::ui
