#include "ui/targets/targets_feature.hpp"

#include <QAction>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QUndoStack>
#include <algorithm>

#include "core/mission/mission_json.hpp"
#include "core/mission/targets_geojson.hpp"
#include "ui/document/commands/set_target_priority_command.hpp"
#include "ui/document/mission_document.hpp"
#include "ui/document/replace_mission_command.hpp"
#include "ui/main_window/dock_action.hpp"
#include "ui/main_window/main_window.hpp"
#include "ui/map/map_model.hpp"
#include "ui/targets/target_verdicts.hpp"
#include "ui/targets/targets_dock.hpp"
#include "ui/targets/targets_session.hpp"
#include "ui/timeline/time_source.hpp"

namespace vizir::ui {
namespace {

/// The same targets in the same order, priorities aside (a result's indices still hold).
bool samePlaces(const std::vector<TargetSpec>& a, const std::vector<TargetSpec>& b) {
  auto same = [](const LatLonDeg& p, const LatLonDeg& q) { return p.lat_deg == q.lat_deg && p.lon_deg == q.lon_deg; };
  if (a.size() != b.size()) return false;
  for (size_t k = 0; k < a.size(); ++k) {
    const TargetSpec &x = a[k], &y = b[k];
    if (x.name != y.name || x.kind != y.kind || !same(x.point_deg, y.point_deg) ||
        x.polygon_deg.size() != y.polygon_deg.size())
      return false;
    for (size_t i = 0; i < x.polygon_deg.size(); ++i)
      if (!same(x.polygon_deg[i], y.polygon_deg[i])) return false;
  }
  return true;
}

QStringList lines(const std::vector<std::string>& v) {
  QStringList out;
  for (const std::string& s : v) out << QString::fromStdString(s);
  return out;
}

}  // namespace

TargetsFeature::TargetsFeature(MainWindow* window, QMenu* fileMenu, QAction* before, QMenu* viewMenu)
    : QObject(window), window_(window), session_(new TargetsSession(this)) {
  loadAct_ = new QAction(tr("Load &Targets (GeoJSON)…"), this);
  loadAct_->setObjectName(QStringLiteral("loadTargetsAction"));
  loadAct_->setStatusTip(tr("Replace the mission's targets by the points and polygons of a GeoJSON file"));
  connect(loadAct_, &QAction::triggered, this, &TargetsFeature::load);
  fileMenu->insertAction(before, loadAct_);

  widget_ = new TargetsDockWidget;
  dock_ = new QDockWidget(tr("Targets"), window);
  dock_->setObjectName(QStringLiteral("targetsDock"));
  dock_->setWidget(widget_);
  window->addDockWidget(Qt::BottomDockWidgetArea, dock_);
  if (auto* plots = window->findChild<QDockWidget*>(QStringLiteral("plotsDock"))) {
    // The last tab of the results under the map; the plots stay in front until targets come.
    QDockWidget* last = plots;
    for (const char* name : {"imvMapsDock", "view3dDock"})
      if (auto* d = window->findChild<QDockWidget*>(QString::fromLatin1(name))) last = d;
    window->tabifyDockWidget(last, dock_);
    plots->raise();
  }
  viewMenu->addAction(showDockAction(dock_));

  MissionDocument* doc = window->document();
  connect(widget_, &TargetsDockWidget::loadRequested, this, &TargetsFeature::load);
  connect(widget_, &TargetsDockWidget::opportunitiesRequested, this, &TargetsFeature::computeOpportunities);
  connect(widget_, &TargetsDockWidget::planRequested, this, &TargetsFeature::plan);
  connect(widget_, &TargetsDockWidget::cancelRequested, session_, &TargetsSession::cancel);
  connect(widget_, &TargetsDockWidget::priorityEdited, this, [doc](int target, int priority) {
    if (target < static_cast<int>(doc->mission().targets.size()))
      doc->undoStack()->push(new SetTargetPriorityCommand(doc, target, priority));
  });
  connect(widget_, &TargetsDockWidget::windowSelected, this, [window](double t_s) {
    TimeSource* time = window->timeSource();
    // The span follows the computed routes; a window outside it widens it.
    if (t_s < time->start_s() || t_s > time->end_s())
      time->setSpan(std::min(time->start_s(), t_s), std::max(time->end_s(), t_s));
    time->setTime(t_s);
  });
  connect(window->timeSource(), &TimeSource::timeChanged, widget_, &TargetsDockWidget::setTime);
  connect(doc, &MissionDocument::missionChanged, this, &TargetsFeature::missionChanged);
  connect(session_, &TargetsSession::busyChanged, widget_, &TargetsDockWidget::setBusy);
  connect(session_, &TargetsSession::progressed, widget_, &TargetsDockWidget::setProgress);
  connect(session_, &TargetsSession::computed, this, [this] {
    if (session_->result()->plan) applyPlan();
    published();
  });
  connect(session_, &TargetsSession::failed, this, [this](const QString& m) {
    window_->log(tr("Targets: %1").arg(m));
    window_->prompts()->reportErrors(window_, tr("Cannot compute the targets' opportunities."), {m});
  });
  connect(session_, &TargetsSession::cancelled, this, [this] { window_->log(tr("Targets: cancelled")); });
  missionChanged();
}

void TargetsFeature::load() {
  const QString path = QFileDialog::getOpenFileName(window_, tr("Load Targets"), QString(),
                                                    tr("GeoJSON (*.geojson *.json);;All files (*)"));
  if (!path.isEmpty()) loadFile(path);
}

bool TargetsFeature::loadFile(const QString& path) {
  MissionDocument* doc = window_->document();
  QStringList problems;
  try {
    Mission m = doc->mission();
    m.targets = loadTargetsGeoJson(path.toStdString());
    doc->undoStack()->push(new ReplaceMissionCommand(
        doc, m, tr("Load %1 targets from %2").arg(m.targets.size()).arg(QFileInfo(path).fileName())));
    window_->log(tr("Loaded %1 targets from %2").arg(m.targets.size()).arg(path));
    dock_->show();
    dock_->raise();
    return true;
  } catch (const ScenarioError& e) {
    problems = lines(e.messages());
  } catch (const std::exception& e) {
    problems << QString::fromStdString(e.what());
  }
  for (const QString& l : problems) window_->log(l);
  window_->prompts()->reportErrors(window_, tr("Cannot load the targets “%1”.").arg(QFileInfo(path).fileName()),
                                   problems);
  return false;
}

void TargetsFeature::computeOpportunities(double t0_s, double t1_s) {
  window_->log(tr("Targets: opportunities of %1 targets in %2 – %3 s")
                   .arg(window_->document()->mission().targets.size())
                   .arg(t0_s, 0, 'f', 0)
                   .arg(t1_s, 0, 'f', 0));
  session_->computeOpportunities(window_->document()->mission(), t0_s, t1_s);
}

void TargetsFeature::plan(double t0_s, double t1_s) {
  window_->log(tr("Targets: planning %1 targets in %2 – %3 s")
                   .arg(window_->document()->mission().targets.size())
                   .arg(t0_s, 0, 'f', 0)
                   .arg(t1_s, 0, 'f', 0));
  session_->plan(window_->document()->mission(), t0_s, t1_s);
}

void TargetsFeature::applyPlan() {
  const TargetsRun& run = *session_->result();
  const TargetPlan& plan = *run.plan;
  MissionDocument* doc = window_->document();
  const size_t n = plan.route_targets.size();
  for (const UnplannedTarget& u : plan.unplanned)
    window_->log(tr("Target '%1' not planned: %2")
                     .arg(QString::fromStdString(run.targets().at(u.target).name), QString::fromStdString(u.reason)));
  if (missionToJson(doc->mission()) != missionToJson(run.mission)) {
    window_->log(tr("Plan: the mission changed while it was planned; nothing added (plan again)"));
    return;
  }
  window_->log(tr("Plan: %1 of %2 targets planned").arg(n).arg(run.targets().size()));
  if (n == 0) return;
  doc->undoStack()->push(new ReplaceMissionCommand(doc, plan.mission, tr("Plan %1 targets").arg(n)));
}

void TargetsFeature::missionChanged() {
  const Mission& m = window_->document()->mission();
  if (session_->result() && !samePlaces(session_->result()->targets(), m.targets)) session_->clear();
  widget_->setMission(m);
  published();
}

void TargetsFeature::published() {
  const TargetsRunPtr& run = session_->result();
  const Mission& m = window_->document()->mission();
  bool stale = false;
  if (run) {
    const std::string now = missionToJson(m);
    stale = now != missionToJson(run->mission) && !(run->plan && now == missionToJson(run->plan->mission));
  }
  widget_->setRun(run, stale);
  window_->mapModel()->setTargetStatuses(targetStatuses(run.get(), m.targets.size()));
}

}  // namespace vizir::ui
