// The mission as a CZML document for CesiumJS (CZML Structure, AGI/Cesium czml-writer wiki):
// a document packet whose clock spans the mission; the satellite with INERTIAL Cartesian
// position samples (m, Lagrange-interpolated) and its body orientation as unitQuaternion
// samples [X, Y, Z, W] of the rotation from body to Earth-fixed axes (CZML's Orientation);
// the ground track; each route's boresight trace as a polyline and its swath as polygons
// coloured by the smear verdict (core/imaging/image_quality: pass, marginal, fail); the slews.
#pragma once

#include <string>

#include "core/interchange/scene_export.hpp"

namespace vizir {

/// The CZML text: a JSON array of packets, one packet a line, final newline.
std::string czmlDocument(const MissionScene& scene);

}  // namespace vizir
