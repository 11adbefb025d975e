// `vizir MISSION --bench-3d SECONDS [--size WxH] [--at-time T]`: the interactive 3D view's frame
// rate while playing (the goal: at least 30 frames/s at 1280x720 on software OpenGL). The real
// SceneView follows a TimeSource playing at x10 from T (default: the first route's start);
// frames shown per second of wall time are printed beside a baseline measured in the same
// process: the same frames rendered back to back by SceneRenderer::render (what `vizir-cli
// render` does, without PNG).
#pragma once

#include <QSize>
#include <QString>
#include <optional>

namespace vizir::gui {

/// Exit status: 0, 2 on a bad mission (message on stderr).
int runBench3d(const QString& mission_path, double seconds, QSize size, std::optional<double> t0_s);

}  // namespace vizir::gui
