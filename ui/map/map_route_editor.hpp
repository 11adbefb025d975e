// Route editing on the map, as undoable commands on the document: in draw mode a click starts a
// route of the chosen kind at the current time, snapped into the nearest window in which the
// satellite sees the first point (MapModel::snapStart; track routes need no point), named
// "Route N", and further clicks add points to it until Enter or a double click finishes it;
// Backspace removes its last point, Escape cancels it (one undoable removal; Escape again leaves
// the tool). hint() says all this for the status bar. In select mode a click selects a point,
// a drag moves it (one command on release), Delete removes the selected point (or a track or
// stereo route, which have no removable point), and a context menu offers the same.
#pragma once

#include <QObject>
#include <QPointF>
#include <optional>

#include "core/mission/mission.hpp"

class QContextMenuEvent;
class QKeyEvent;
class QMouseEvent;
class QWidget;

namespace vizir::ui {

class MapModel;
class MapView;
class MissionDocument;

class MapRouteEditor : public QObject {
  Q_OBJECT

 public:
  static constexpr double kPickRadius_px = 9.0;

  MapRouteEditor(MissionDocument* doc, MapModel* model, QObject* parent = nullptr);

  /// nullopt: select/move mode; a kind: draw routes of that kind.
  void setDrawKind(std::optional<RouteKind> kind);
  std::optional<RouteKind> drawKind() const { return drawKind_; }
  /// Start time given to new routes (the timeline's current time).
  void setNewRouteStart(double t_s) { newStart_s_ = t_s; }
  /// The route that clicks extend, -1 when none.
  int drawingRoute() const { return drawing_; }
  void finishDrawing();
  /// Removes the route being drawn (an undoable command); nothing when none is.
  void cancelDrawing();
  /// Removes the last point of the route being drawn (the route itself with its only point).
  void removeLastPoint();
  /// What the active tool does with a click and which keys finish, cancel or take back a point
  /// (for the status bar); empty in select mode.
  QString hint() const;
  /// "Route N": N the smallest number from the route count + 1 that no route's name uses.
  static std::string newRouteName(const Mission& m);

  /// (route, point) of the route point nearest `p` within the pick radius.
  std::optional<std::pair<int, int>> pick(const MapView& v, const QPointF& p) const;

  // Forwarded by the widget; true when the event was used (the widget pans otherwise).
  bool mousePress(const MapView& v, QMouseEvent* e);
  bool mouseMove(const MapView& v, QMouseEvent* e);
  bool mouseRelease(const MapView& v, QMouseEvent* e);
  bool mouseDoubleClick(const MapView& v, QMouseEvent* e);
  bool key(QKeyEvent* e);
  void contextMenu(const MapView& v, QContextMenuEvent* e, QWidget* parent);

  void deleteSelection();
  void deleteRoute(int route);

 signals:
  void drawKindChanged(std::optional<vizir::RouteKind> kind);
  /// hint() may have changed (tool, route being drawn, its points).
  void hintChanged();

 private:
  void addPoint(const LatLonDeg& p);
  void setDrawing(int route);

  MissionDocument* doc_;
  MapModel* model_;
  std::optional<RouteKind> drawKind_;
  double newStart_s_ = 0.0;
  int drawing_ = -1;
  // A drag in progress: the route, its point and where the press was.
  int dragRoute_ = -1, dragPoint_ = -1;
  QPointF pressPos_;
  bool dragged_ = false;
};

}  // namespace vizir::ui
