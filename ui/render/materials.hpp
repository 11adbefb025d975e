// The scene's three small GLSL 3.30 materials (Qt 3D OpenGL renderer):
//  - Earth: day image and night lights blended across the terminator, lit by the Sun;
//  - vertex colour, unlit: lines, points, the swath;
//  - solid colour lit by the Sun (Lambert plus ambient): the satellite model.
#pragma once

#include <QColor>
#include <QVector3D>
#include <Qt3DRender/QMaterial>
#include <Qt3DRender/QParameter>

namespace vizir::render {

struct EarthMaterial {
  Qt3DRender::QMaterial* material = nullptr;
  Qt3DRender::QParameter* sun_ecef = nullptr;  ///< unit vector, ECEF axes
  Qt3DRender::QAbstractTexture *day = nullptr, *night = nullptr;  ///< loaded asynchronously
};

/// The Earth's shaders (GLSL 330 core; attribute vertexPosition on Qt's Y-up unit sphere, uniforms
/// modelViewProjection, dayTexture, nightTexture, sunEcef): the scene's, and the plain-OpenGL
/// baseline's (osmesa_earth_baseline.hpp).
const char* earthVertexShader();
const char* earthFragmentShader();

/// `day_path`, `night_path`: equirectangular images, longitude -180 at the left edge.
EarthMaterial makeEarthMaterial(const QString& day_path, const QString& night_path,
                                Qt3DCore::QNode* parent);

/// Unlit per-vertex colour; `line_width_px` / `point_size_px` set the raster state.
Qt3DRender::QMaterial* makeVertexColourMaterial(float line_width_px, float point_size_px,
                                                Qt3DCore::QNode* parent);

struct LitMaterial {
  Qt3DRender::QMaterial* material = nullptr;
  Qt3DRender::QParameter* sun_world = nullptr;
};
LitMaterial makeLitMaterial(const QColor& colour, Qt3DCore::QNode* parent);

}  // namespace vizir::render
