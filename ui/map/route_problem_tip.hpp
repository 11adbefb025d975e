// The map's tooltip over a route without an answer or with a warning (the last computation's
// messages, ComputeResult::routes[k].error / warnings): near one of its points or the lines
// between them, e.g. "/routes/2 ('pass 2'): at t = 611 s the line of sight ... misses the Earth".
#pragma once

#include <QPointF>
#include <QString>

namespace vizir::ui {

class MapModel;
class MapView;

/// The text for the route nearest `pos` within `radius_px` that has a message ("" when none).
QString routeProblemTip(const MapView& view, const MapModel& model, const QPointF& pos, double radius_px = 8.0);

}  // namespace vizir::ui
