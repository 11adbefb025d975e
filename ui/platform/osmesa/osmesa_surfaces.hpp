// Window and offscreen surfaces of the osmesa platform: plain memory buffers the OSMesa
// context renders into (RGBA, bottom row first, as OSMesa writes them).
#pragma once

#include <QImage>
#include <qpa/qplatformoffscreensurface.h>
#include <qpa/qplatformwindow.h>
#include <vector>

namespace vizir::osmesa {

/// The colour buffer of one surface, resized to the surface on each makeCurrent.
class SurfaceBuffer {
 public:
  virtual ~SurfaceBuffer() = default;
  virtual QSize pixelSize() const = 0;
  unsigned char* pixels(QSize size);  ///< (re)allocates for `size`
  QImage toImage() const;             ///< top row first
 private:
  std::vector<unsigned char> pixels_;
  QSize size_;
};

class OsmesaWindow : public QPlatformWindow, public SurfaceBuffer {
 public:
  explicit OsmesaWindow(QWindow* window);
  void setGeometry(const QRect& rect) override;
  void setVisible(bool visible) override;
  void requestActivateWindow() override;
  WId winId() const override { return id_; }
  QSize pixelSize() const override;

 private:
  WId id_;
};

class OsmesaOffscreenSurface : public QPlatformOffscreenSurface, public SurfaceBuffer {
 public:
  using QPlatformOffscreenSurface::QPlatformOffscreenSurface;
  bool isValid() const override { return true; }
  QSize pixelSize() const override { return {1, 1}; }  ///< render into an FBO (doc/rendering.md §3)
};

}  // namespace vizir::osmesa
