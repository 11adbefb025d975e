// The map's tooltip over a curve route's span: its largest geodesic curvature against 000
// eq 12's limit (MapModel::curvatureMarks), e.g. "route 3, points 1-2: curvature 2.1e-05 1/m,
// limit 9.2e-06 1/m: beyond the limit".
#pragma once

#include <QPointF>
#include <QString>

namespace vizir::ui {

class MapModel;
class MapView;

/// The text for the span nearest `pos` within `radius_px` ("" when none).
QString curvatureTip(const MapView& view, const MapModel& model, const QPointF& pos, double radius_px = 6.0);

}  // namespace vizir::ui
