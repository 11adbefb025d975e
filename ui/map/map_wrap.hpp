// Longitude wrapping for the map's painters: a polyline unwrapped into screen pixels (no jump
// of more than 180 degrees) and every visible 360-degree copy of it.
#pragma once

#include <QPainter>
#include <QPolygonF>
#include <algorithm>

#include "ui/map/map_view.hpp"

namespace vizir::ui {

/// A polyline in screen pixels with longitudes unwrapped (no jump of more than 180 degrees),
/// plus its longitude range for wrapOffsets.
struct Unwrapped {
  QPolygonF poly;
  double lon_min = 1e9, lon_max = -1e9;
};

template <class Pts, class Lat, class Lon>
Unwrapped unwrap(const MapView& v, const Pts& pts, Lat lat, Lon lon) {
  Unwrapped u;
  double prev = 0.0;
  bool first = true;
  for (const auto& q : pts) {
    double l = lon(q);
    if (!first) {
      while (l - prev > 180.0) l -= 360.0;
      while (l - prev < -180.0) l += 360.0;
    }
    first = false;
    prev = l;
    u.lon_min = std::min(u.lon_min, l);
    u.lon_max = std::max(u.lon_max, l);
    u.poly << v.toScreen(lat(q), l);
  }
  return u;
}

template <class Pts>
Unwrapped unwrapGeo(const MapView& v, const Pts& pts) {
  return unwrap(v, pts, [](const auto& q) { return q.lat_deg; },
                [](const auto& q) { return q.lon_deg; });
}

/// Calls draw() once per visible copy, the painter shifted by the copy's 360-degree offset.
template <class F>
void forEachCopy(QPainter& p, const MapView& v, double lon_min, double lon_max, F draw) {
  for (double off : v.wrapOffsets(lon_min, lon_max)) {
    p.save();
    p.translate(off / v.degPerPx(), 0.0);
    draw();
    p.restore();
  }
}

}  // namespace vizir::ui
