// A QPlatformOpenGLContext on an OSMesa context (software Mesa, no X server, no GPU). Every GL
// entry point is resolved through OSMesaGetProcAddress: QtGui also loads libOpenGL.so.0, which
// exports the same gl* names, so a direct call could reach the wrong library (doc/rendering.md §3).
#pragma once

#include <GL/osmesa.h>
#include <QSurfaceFormat>
#include <qpa/qplatformopenglcontext.h>

namespace vizir::osmesa {

class OsmesaContext : public QPlatformOpenGLContext {
 public:
  OsmesaContext(const QSurfaceFormat& requested, OsmesaContext* share);
  ~OsmesaContext() override;

  QSurfaceFormat format() const override { return format_; }
  bool makeCurrent(QPlatformSurface* surface) override;
  void doneCurrent() override;
  void swapBuffers(QPlatformSurface*) override {}
  bool isValid() const override { return context_ != nullptr; }
  bool isSharing() const override { return shared_; }
  QFunctionPointer getProcAddress(const char* name) override;

 private:
  OSMesaContext context_ = nullptr;
  QSurfaceFormat format_;
  bool shared_ = false;
};

}  // namespace vizir::osmesa
