// Offscreen Qt 3D rendering of a SceneState into a QImage: one aspect engine with the OpenGL
// renderer, a QOffscreenSurface, a colour + depth QRenderTarget of the frame's size (offscreen
// surfaces are 1x1: doc/rendering.md) and a QRenderCapture. The same object serves the CLI (osmesa
// platform) and the interactive widget (any platform with OpenGL), so both show one picture.
// Create it on the GUI thread after QGuiApplication; set QT3D_RENDERER=opengl before (done by
// prepareRenderEnvironment()).
#pragma once

#include <QImage>
#include <QObject>
#include <QSize>
#include <functional>
#include <memory>

#include "ui/render/scene_state.hpp"
#include "ui/render/camera_setup.hpp"

namespace vizir::render {

/// Process environment for Qt 3D offscreen work: the OpenGL renderer (RHI captures are
/// mirrored and RHI crashes with offscreen surfaces), a 3.3 core default format. Call before
/// the QGuiApplication is created.
void prepareRenderEnvironment();

/// True when this platform gives an OpenGL context (osmesa, xcb; not offscreen): without one a
/// SceneRenderer draws nothing.
bool openGlAvailable();

class SceneRenderer : public QObject {
  Q_OBJECT
 public:
  explicit SceneRenderer(QSize size, QObject* parent = nullptr);
  ~SceneRenderer() override;

  QSize size() const { return size_; }
  void resize(QSize size);

  /// Renders and waits (runs a local event loop until the capture completes).
  QImage render(const SceneState& scene, const ViewSpec& view);
  /// Starts a frame; `done` is called on this thread with the image. One frame at a time:
  /// a request while another is pending replaces it once the first completes.
  void renderAsync(const SceneState& scene, const ViewSpec& view,
                   std::function<void(QImage)> done);

  /// The Earth's images are uploaded: frames from now on are complete (the first ones of a new
  /// renderer may lack them; render() waits for them, renderAsync() callers check this).
  bool texturesSettled() const;

  /// GL_RENDERER / GL_VERSION of the context Qt 3D renders with (after the first frame).
  QString glDescription() const;

 private:
  void pump();
  struct Impl;
  std::unique_ptr<Impl> d_;
  QSize size_;
};

}  // namespace vizir::render
