// Targets from a GeoJSON file (RFC 7946): a FeatureCollection (or a single Feature) of
// Point features (point targets) and Polygon features (area targets: the outer ring, closed as
// GeoJSON requires, its closing point dropped; holes are refused). Each feature's properties:
// "name" (a non-empty string, unique) and optionally "priority" (a whole number in [0, 1000],
// larger first; default 0). Coordinates are GeoJSON's [longitude, latitude(, altitude)], degrees
// (the altitude is ignored: targets lie on the ellipsoid). Other members and properties are
// allowed and ignored (GeoJSON's foreign members). Every problem names the file and the feature's
// JSON pointer: "t.geojson: /features/2/geometry/type: ..."; the value rules are the scenario's
// "targets" rules (core/mission/mission_validate.cpp).
#pragma once

#include <string>
#include <vector>

#include "core/mission/mission.hpp"

namespace vizir {

/// Throws ScenarioError listing every problem; `file_label` prefixes each message.
std::vector<TargetSpec> parseTargetsGeoJson(const std::string& text, const std::string& file_label);

/// Reads and parses a file (an unreadable or empty one is a ScenarioError too).
std::vector<TargetSpec> loadTargetsGeoJson(const std::string& path);

}  // namespace vizir
