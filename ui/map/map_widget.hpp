// The interactive map: paints the MapModel with paintMap, zooms with the wheel about the cursor,
// pans by dragging empty ground (or with the middle button), reports the cursor's lat/lon and
// hands clicks, drags and keys to the MapRouteEditor. Until the user touches the map (a press,
// the wheel) it fits the world centred on the routes; after that it never moves by itself, so
// a click lands where it was aimed however the routes change (fitToRoutes: a new mission).
#pragma once

#include <QWidget>

#include "ui/map/map_painter.hpp"
#include "ui/map/map_view.hpp"

namespace vizir::ui {

class MapModel;
class MapRouteEditor;

class MapWidget : public QWidget {
  Q_OBJECT

 public:
  MapWidget(MapModel* model, MapRouteEditor* editor, QWidget* parent = nullptr);

  MapView& view() { return view_; }
  const MapView& view() const { return view_; }
  MapModel* model() const { return model_; }
  MapRouteEditor* editor() const { return editor_; }
  QSize sizeHint() const override { return {720, 360}; }
  /// Fits the world centred on the routes and follows them again until the next touch (called
  /// when another mission is opened or a new one started).
  void fitToRoutes();
  /// The user has pressed on, dragged or zoomed the map: it stays where it is.
  bool touched() const { return touched_; }
  /// The layers drawn (View > Map Layers).
  const MapPaintOptions& paintOptions() const { return options_; }
  void setPaintOptions(const MapPaintOptions& options);

 signals:
  void cursorMoved(double lat_deg, double lon_deg);
  void cursorLeft();

 protected:
  void paintEvent(QPaintEvent*) override;
  void resizeEvent(QResizeEvent*) override;
  void wheelEvent(QWheelEvent* e) override;
  void mousePressEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void mouseReleaseEvent(QMouseEvent* e) override;
  void mouseDoubleClickEvent(QMouseEvent* e) override;
  void keyPressEvent(QKeyEvent* e) override;
  void contextMenuEvent(QContextMenuEvent* e) override;
  void leaveEvent(QEvent*) override;
  bool event(QEvent* e) override;  ///< tooltips: curvature of a curve route's span

 private:
  void fit();
  MapModel* model_;
  MapRouteEditor* editor_;
  MapView view_;
  MapPaintOptions options_;
  bool touched_ = false;
  bool panning_ = false;
  QPointF lastPos_;
};

}  // namespace vizir::ui
