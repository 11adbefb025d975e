// The text overlay and the smear colour legend, painted with QPainter onto a rendered frame
// (thread-safe on a QImage: the CLI paints on its encoder threads).
#pragma once

#include <QImage>

#include "ui/render/scene_state.hpp"

namespace vizir::render {

void paintOverlay(QImage& frame, const SceneState& scene);

}  // namespace vizir::render
