#include "ui/map/map_widget.hpp"

#include <QContextMenuEvent>
#include <QMouseEvent>
#include <QHelpEvent>
#include <QPainter>
#include <QToolTip>
#include <QWheelEvent>
#include <cmath>

#include "ui/map/curvature_tip.hpp"
#include "ui/map/route_problem_tip.hpp"
#include "ui/map/map_model.hpp"
#include "ui/map/map_painter.hpp"
#include "ui/map/map_route_editor.hpp"

namespace vizir::ui {

MapWidget::MapWidget(MapModel* model, MapRouteEditor* editor, QWidget* parent)
    : QWidget(parent), model_(model), editor_(editor) {
  setObjectName(QStringLiteral("mapWidget"));
  setMouseTracking(true);
  setFocusPolicy(Qt::StrongFocus);
  setAttribute(Qt::WA_OpaquePaintEvent);
  setMinimumSize(200, 100);
  connect(model_, &MapModel::changed, this, [this] {
    if (!touched_) fit();
    update();
  });
  connect(editor_, &MapRouteEditor::drawKindChanged, this, [this](std::optional<RouteKind> k) {
    setCursor(k ? Qt::CrossCursor : Qt::ArrowCursor);
  });
}

void MapWidget::paintEvent(QPaintEvent*) {
  QPainter p(this);
  paintMap(p, view_, *model_, options_);
}

void MapWidget::setPaintOptions(const MapPaintOptions& options) {
  options_ = options;
  update();
}

void MapWidget::resizeEvent(QResizeEvent*) {
  view_.setSize(size());
  if (!touched_) fit();
}

void MapWidget::fitToRoutes() {
  touched_ = false;
  fit();
  update();
}

void MapWidget::fit() {
  // Until the user touches the map: pole to pole, centred on the routes (their points' mean
  // longitude on the circle), else on the Greenwich meridian.
  double sx = 0.0, sy = 0.0;
  for (size_t k = 0; k < model_->mission().routes.size(); ++k)
    for (const LatLonDeg& p : model_->pointsOf(static_cast<int>(k))) {
      sx += std::cos(p.lon_deg * M_PI / 180.0);
      sy += std::sin(p.lon_deg * M_PI / 180.0);
    }
  view_.fitWorld(sx == 0.0 && sy == 0.0 ? 0.0 : std::atan2(sy, sx) * 180.0 / M_PI);
}

void MapWidget::wheelEvent(QWheelEvent* e) {
  const double steps = e->angleDelta().y() / 120.0;
  view_.zoomAt(e->position(), std::pow(0.8, steps));
  touched_ = true;
  update();
  e->accept();
}

void MapWidget::mousePressEvent(QMouseEvent* e) {
  setFocus(Qt::MouseFocusReason);
  touched_ = true;  // a click draws, selects or pans: from now on the map holds still
  if (e->button() == Qt::MiddleButton || (e->button() == Qt::LeftButton && !editor_->mousePress(view_, e))) {
    panning_ = true;
    lastPos_ = e->position();
    setCursor(Qt::ClosedHandCursor);
  }
}

void MapWidget::mouseMoveEvent(QMouseEvent* e) {
  const GeoDeg g = view_.toGeo(e->position());
  if (std::abs(g.lat_deg) <= 90.0)
    emit cursorMoved(g.lat_deg, g.lon_deg);
  else
    emit cursorLeft();
  if (panning_) {
    view_.panBy(e->position() - lastPos_);
    lastPos_ = e->position();
    update();
    return;
  }
  editor_->mouseMove(view_, e);
}

void MapWidget::mouseReleaseEvent(QMouseEvent* e) {
  if (panning_) {
    panning_ = false;
    setCursor(editor_->drawKind() ? Qt::CrossCursor : Qt::ArrowCursor);
    return;
  }
  editor_->mouseRelease(view_, e);
}

void MapWidget::mouseDoubleClickEvent(QMouseEvent* e) {
  if (!editor_->mouseDoubleClick(view_, e)) QWidget::mouseDoubleClickEvent(e);
}

void MapWidget::keyPressEvent(QKeyEvent* e) {
  if (!editor_->key(e)) QWidget::keyPressEvent(e);
}

void MapWidget::contextMenuEvent(QContextMenuEvent* e) { editor_->contextMenu(view_, e, this); }

void MapWidget::leaveEvent(QEvent*) { emit cursorLeft(); }

bool MapWidget::event(QEvent* e) {
  if (e->type() != QEvent::ToolTip) return QWidget::event(e);
  auto* h = static_cast<QHelpEvent*>(e);
  QString tip = curvatureTip(view_, *model_, h->pos());
  if (tip.isEmpty()) tip = routeProblemTip(view_, *model_, h->pos());
  if (tip.isEmpty())
    QToolTip::hideText();
  else
    QToolTip::showText(h->globalPos(), tip, this);
  return true;
}

}  // namespace vizir::ui
