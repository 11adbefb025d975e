// Draws a MapModel through a MapView on any QPainter (widget, QImage, PDF, the CLI's picture):
// day image (or ocean colour), night side and sub-solar point, graticule, ground track with time
// ticks, routes (red when the plan found them out of reach), boresight traces (red beyond the
// field of regard), the swath swept so far and each array's footprint now.
#pragma once

class QPainter;

namespace vizir::ui {

class MapModel;
class MapView;

struct MapPaintOptions {
  bool graticule = true;
  bool night = true;
  bool groundTrack = true;
  bool swath = true;
};

void paintMap(QPainter& p, const MapView& view, const MapModel& model,
              const MapPaintOptions& options = {});

}  // namespace vizir::ui
