// Draws a MapModel through a MapView on any QPainter (widget, QImage, PDF, the CLI's picture):
// day image (or ocean colour), night side and sub-solar point, graticule, ground track with time
// ticks, routes (red when the plan found them out of reach), boresight traces (red beyond the
// field of regard), the swath swept so far and each array's footprint now; for the selected
// route, the ground track's visibility windows (thick green, with their times) and its points
// and segments coloured by off-nadir angle (offNadirColour); spans of curve routes beyond the
// curvature limit (MapModel::curvatureMarks) thick red, and the worst one named in the caption;
// the mission's targets coloured by their verdicts (targets_layer.hpp).
#pragma once

#include <QColor>
#include <QString>

class QPainter;

namespace vizir::ui {

class MapModel;
class MapView;

struct MapPaintOptions {
  bool graticule = true;
  bool night = true;
  bool groundTrack = true;
  bool swath = true;
  bool targets = true;  ///< the Targets layer (targets_layer.hpp)
};

/// Share of the field of regard beyond which a route turns amber.
constexpr double kOffNadirAmberFraction = 0.8;
/// Spans of curve routes beyond 000 eq 12's curvature limit.
inline const QColor kCurvatureBad{230, 40, 40};
/// "NAME: curvature K 1/m > limit L 1/m (000 eq 12)" for the selected route if it has spans
/// beyond the limit, else the first route that has; "" when none.
QString curvatureStatus(const MapModel& model);
/// Green up to 0.8 of the limit, amber up to the limit, red beyond.
QColor offNadirColour(double off_nadir_deg, double limit_deg);

void paintMap(QPainter& p, const MapView& view, const MapModel& model,
              const MapPaintOptions& options = {});

}  // namespace vizir::ui
