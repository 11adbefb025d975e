// The mission as KML 2.2 (OGC 07-147r2) for Google Earth and QGIS: the ground track, each
// route's boresight trace (LineString) and swath (Polygons in the colour of the smear verdict),
// the slews, and the satellite as a gx:Track at its altitude; every feature with its TimeSpan.
#pragma once

#include <string>

#include "core/interchange/scene_export.hpp"

namespace vizir {

std::string kmlDocument(const MissionScene& scene);

}  // namespace vizir
