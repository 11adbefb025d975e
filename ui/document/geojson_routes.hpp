// Routes as GeoJSON (RFC 7946, opens in QGIS): a FeatureCollection, one Feature per route with
// the scenario's route keys as properties (kind, law, start_s, name, ...). Orthodromic and curve
// routes are LineStrings, areas Polygons (ring closed), stereo targets Points, tracks have a null
// geometry. Coordinates are [lon, lat] as GeoJSON requires (the scenario's pairs are [lat, lon]).
#pragma once

#include <QByteArray>
#include <QString>
#include <vector>

#include "core/mission/mission.hpp"

namespace vizir::ui {

QByteArray routesToGeoJson(const std::vector<RouteSpec>& routes);
/// Parses a FeatureCollection; a feature without "kind" gets it from its geometry (LineString:
/// orthodromic for 2 points, curve for more; Polygon: area; Point: stereo). Throws InputError
/// "label: /features/3/geometry: ..." on anything else.
std::vector<RouteSpec> routesFromGeoJson(const QByteArray& text, const QString& label);

/// Files: atomic write; read with errors naming the file.
void saveGeoJsonRoutes(const Mission& m, const QString& path);
std::vector<RouteSpec> loadGeoJsonRoutes(const QString& path);

}  // namespace vizir::ui
