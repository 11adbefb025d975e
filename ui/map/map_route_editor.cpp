#include "ui/map/map_route_editor.hpp"

#include <QContextMenuEvent>
#include <QKeyEvent>
#include <QMenu>
#include <QMouseEvent>
#include <cmath>

#include "core/mission/mission_names.hpp"
#include "ui/document/commands/add_route_command.hpp"
#include "ui/document/commands/add_route_point_command.hpp"
#include "ui/document/commands/move_route_point_command.hpp"
#include "ui/document/commands/remove_route_command.hpp"
#include "ui/document/commands/remove_route_point_command.hpp"
#include "ui/document/mission_document.hpp"
#include "ui/document/route_points.hpp"
#include "ui/map/map_model.hpp"
#include "ui/map/map_view.hpp"
#include "ui/util/mission_names.hpp"

namespace vizir::ui {
namespace {

constexpr double kDragThreshold_px = 3.0;

LatLonDeg toLatLon(const GeoDeg& g) { return {g.lat_deg, g.lon_deg}; }

}  // namespace

MapRouteEditor::MapRouteEditor(MissionDocument* doc, MapModel* model, QObject* parent)
    : QObject(parent), doc_(doc), model_(model) {
  // Undo/redo or loading may remove the route being drawn.
  connect(doc_, &MissionDocument::missionChanged, this, [this] {
    if (drawing_ >= static_cast<int>(doc_->mission().routes.size())) drawing_ = -1;
    if (drawKind_) emit hintChanged();  // the count of points
  });
}

void MapRouteEditor::setDrawKind(std::optional<RouteKind> kind) {
  setDrawing(-1);
  if (kind == drawKind_) return;
  drawKind_ = kind;
  emit drawKindChanged(kind);
  emit hintChanged();
}

void MapRouteEditor::setDrawing(int route) {
  if (route == drawing_) return;
  drawing_ = route;
  emit hintChanged();
}

void MapRouteEditor::finishDrawing() { setDrawing(-1); }

void MapRouteEditor::cancelDrawing() {
  if (drawing_ >= 0) deleteRoute(drawing_);
}

void MapRouteEditor::removeLastPoint() {
  if (drawing_ < 0) return;
  const int n = static_cast<int>(routePoints(doc_->mission().routes[drawing_]).size());
  if (n <= 1) {
    cancelDrawing();
    return;
  }
  doc_->undoStack()->push(new RemoveRoutePointCommand(doc_, drawing_, n - 1));
  model_->select(drawing_, n - 2);
}

std::string MapRouteEditor::newRouteName(const Mission& m) {
  for (std::size_t n = m.routes.size() + 1;; ++n) {
    const std::string name = "Route " + std::to_string(n);
    bool used = false;
    for (const RouteSpec& r : m.routes) used = used || r.name == name;
    if (!used) return name;
  }
}

QString MapRouteEditor::hint() const {
  if (!drawKind_) return {};
  const QString esc = tr("Esc: back to Select");
  switch (*drawKind_) {
    case RouteKind::Track:
      return tr("Track: click the map to add a %1 s track route at the timeline's time · %2")
          .arg(kDefaultTrackDuration_s).arg(esc);
    case RouteKind::Stereo:
      return tr("Stereo: click a target to add a stereo pair of it · %1").arg(esc);
    default: break;
  }
  const QString kind = routeKindName(*drawKind_);
  if (drawing_ < 0)
    return tr("%1: click the map to start a route (at least %2 points) · %3")
        .arg(kind).arg(minimumPoints(*drawKind_)).arg(esc);
  const RouteSpec& r = doc_->mission().routes[drawing_];
  const int n = static_cast<int>(routePoints(r).size());
  return tr("%1 (%2, %3 of at least %4 points): click to add a point · Enter or double-click "
            "finishes · Backspace removes the last point · Esc cancels the route")
      .arg(r.name.empty() ? tr("route %1").arg(drawing_) : QString::fromStdString(r.name), kind).arg(n).arg(minimumPoints(*drawKind_));
}

std::optional<std::pair<int, int>> MapRouteEditor::pick(const MapView& v, const QPointF& p) const {
  std::optional<std::pair<int, int>> best;
  double bestD = kPickRadius_px;
  const int n = static_cast<int>(doc_->mission().routes.size());
  for (int k = 0; k < n; ++k) {
    const std::vector<LatLonDeg> pts = model_->pointsOf(k);
    for (int i = 0; i < static_cast<int>(pts.size()); ++i)
      for (double off : v.wrapOffsets(pts[i].lon_deg, pts[i].lon_deg)) {
        const QPointF q = v.toScreen(pts[i].lat_deg, pts[i].lon_deg + off);
        const double d = std::hypot(q.x() - p.x(), q.y() - p.y());
        if (d <= bestD) {
          bestD = d;
          best = std::make_pair(k, i);
        }
      }
  }
  return best;
}

void MapRouteEditor::addPoint(const LatLonDeg& p) {
  const RouteKind kind = *drawKind_;
  if (drawing_ >= 0 && takesPoints(kind)) {
    // The start follows the whole route drawn so far (route_start.hpp), in the same undo step.
    const RouteSpec& spec = doc_->mission().routes[drawing_];
    std::vector<LatLonDeg> pts = routePoints(spec);
    pts.push_back(p);
    std::optional<double> start = model_->drawnRouteStart(spec, pts);
    if (start && *start == spec.start_s) start.reset();
    doc_->undoStack()->push(new AddRoutePointCommand(doc_, drawing_, p, start));
    model_->select(drawing_, static_cast<int>(routePoints(doc_->mission().routes[drawing_]).size()) - 1);
    return;
  }
  RouteSpec r;
  r.kind = kind;
  r.name = newRouteName(doc_->mission());
  r.law = defaultLaw(kind);
  // In the visibility window nearest to where it was drawn (route_start.hpp), else at the
  // current time snapped into the nearest window that sees the point; a track route has no
  // point to see.
  const double start = kind == RouteKind::Track
                           ? newStart_s_
                           : model_->drawnRouteStart(r, {p}).value_or(model_->snapStart({p}, r.height_m, newStart_s_));
  r.start_s = std::max(0.0, std::round(start));
  if (kind == RouteKind::Track) r.duration_s = kDefaultTrackDuration_s;
  setRoutePoints(r, {p});
  auto* cmd = new AddRouteCommand(doc_, r);
  const int k = cmd->index();
  doc_->undoStack()->push(cmd);
  setDrawing(takesPoints(kind) ? k : -1);
  model_->select(k, kind == RouteKind::Track ? -1 : 0);
}

bool MapRouteEditor::mousePress(const MapView& v, QMouseEvent* e) {
  if (e->button() != Qt::LeftButton) return false;
  if (drawKind_) {
    addPoint(toLatLon(v.toGeo(e->position())));
    return true;
  }
  const auto hit = pick(v, e->position());
  if (!hit) {
    model_->select(-1);
    return false;  // the widget pans
  }
  model_->select(hit->first, hit->second);
  dragRoute_ = hit->first;
  dragPoint_ = hit->second;
  pressPos_ = e->position();
  dragged_ = false;
  return true;
}

bool MapRouteEditor::mouseMove(const MapView& v, QMouseEvent* e) {
  if (dragRoute_ < 0) return false;
  const QPointF d = e->position() - pressPos_;
  if (!dragged_ && std::hypot(d.x(), d.y()) < kDragThreshold_px) return true;
  dragged_ = true;
  std::vector<LatLonDeg> pts = routePoints(doc_->mission().routes[dragRoute_]);
  pts.at(dragPoint_) = toLatLon(v.toGeo(e->position()));
  model_->setPreview(dragRoute_, pts);
  return true;
}

bool MapRouteEditor::mouseRelease(const MapView& v, QMouseEvent* e) {
  if (dragRoute_ < 0 || e->button() != Qt::LeftButton) return false;
  const int route = dragRoute_, point = dragPoint_;
  dragRoute_ = dragPoint_ = -1;
  model_->clearPreview();
  if (dragged_)
    doc_->undoStack()->push(
        new MoveRoutePointCommand(doc_, route, point, toLatLon(v.toGeo(e->position()))));
  dragged_ = false;
  return true;
}

bool MapRouteEditor::mouseDoubleClick(const MapView&, QMouseEvent* e) {
  if (!drawKind_ || e->button() != Qt::LeftButton) return false;
  finishDrawing();
  return true;
}

bool MapRouteEditor::key(QKeyEvent* e) {
  switch (e->key()) {
    case Qt::Key_Backspace:
      if (drawing_ >= 0) {
        removeLastPoint();
        return true;
      }
      [[fallthrough]];
    case Qt::Key_Delete:
      deleteSelection();
      return true;
    case Qt::Key_Return:
    case Qt::Key_Enter:
      finishDrawing();
      return true;
    case Qt::Key_Escape:
      if (drawing_ >= 0)
        cancelDrawing();
      else
        setDrawKind(std::nullopt);
      return true;
    default: return false;
  }
}

void MapRouteEditor::deleteSelection() {
  const int k = model_->selectedRoute(), i = model_->selectedPoint();
  if (k < 0 || k >= static_cast<int>(doc_->mission().routes.size())) return;
  const RouteSpec& r = doc_->mission().routes[k];
  if (i >= 0 && takesPoints(r.kind)) {
    doc_->undoStack()->push(new RemoveRoutePointCommand(doc_, k, i));
    const int left = static_cast<int>(routePoints(doc_->mission().routes[k]).size());
    model_->select(k, left == 0 ? -1 : std::min(i, left - 1));
  } else {
    deleteRoute(k);
  }
}

void MapRouteEditor::deleteRoute(int route) {
  if (route == drawing_) setDrawing(-1);
  else if (route < drawing_) setDrawing(drawing_ - 1);
  model_->select(-1);
  doc_->undoStack()->push(new RemoveRouteCommand(doc_, route));
}

void MapRouteEditor::contextMenu(const MapView& v, QContextMenuEvent* e, QWidget* parent) {
  const auto hit = pick(v, e->pos());
  QMenu menu(parent);
  if (hit) {
    model_->select(hit->first, hit->second);
    const RouteKind kind = doc_->mission().routes[hit->first].kind;
    if (takesPoints(kind))
      menu.addAction(tr("Delete point %1").arg(hit->second),
                     [this, hit] { doc_->undoStack()->push(new RemoveRoutePointCommand(doc_, hit->first, hit->second)); model_->select(hit->first); });
    menu.addAction(tr("Delete route %1").arg(hit->first), [this, hit] { deleteRoute(hit->first); });
  }
  if (drawing_ >= 0) {
    menu.addAction(tr("Finish route"), [this] { finishDrawing(); });
    menu.addAction(tr("Remove last point"), [this] { removeLastPoint(); });
    menu.addAction(tr("Cancel route"), [this] { cancelDrawing(); });
  }
  if (drawKind_) menu.addAction(tr("Stop drawing"), [this] { setDrawKind(std::nullopt); });
  if (menu.isEmpty()) return;
  menu.exec(e->globalPos());
}

}  // namespace vizir::ui
