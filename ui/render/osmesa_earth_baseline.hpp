// The baseline of the renderer's benchmark: the same Earth as the scene (Qt's 96 x 192 unit
// sphere, the scene's own shaders and day/night textures, doc/rendering.md) drawn by plain OpenGL
// 3.3 core on an OSMesa context of the same size, read back as the scene's frames are. What
// llvmpipe allows on this machine for the Earth alone: `vizir-cli render --bench` prints the
// scene's frame time beside it and their ratio.
#pragma once

#include <QImage>
#include <QSize>
#include <string>

namespace vizir::render {

struct BaselineTiming {
  double frame_ms = 0.0;   ///< draw + glFinish + read back, mean over the timed frames
  int frames = 0;
  std::string gl;          ///< GL_RENDERER, GL_VERSION
  QImage last;             ///< the last frame (for a test: the Earth is there)
};

/// Renders `frames` frames (after 3 untimed ones), the camera turning about the Earth so every
/// frame differs. Throws std::runtime_error when OSMesa gives no 3.3 core context or a shader
/// does not compile. Uses only functions resolved by OSMesaGetProcAddress (QtGui's libOpenGL
/// exports the same names, doc/rendering.md).
BaselineTiming osmesaEarthBaseline(QSize size, int frames, const QImage& day, const QImage& night);

}  // namespace vizir::render
