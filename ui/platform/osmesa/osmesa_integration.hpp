// The `osmesa` Qt platform: windows and offscreen surfaces as memory buffers, OpenGL through
// OSMesa, raster backing stores (QWidget::grab works), fontconfig fonts, the Unix event loop.
// Load it with QT_QPA_PLATFORM_PLUGIN_PATH=<build>/plugins QT_QPA_PLATFORM=osmesa.
#pragma once

#include <memory>
#include <qpa/qplatformintegration.h>
#include <qpa/qplatformscreen.h>

namespace vizir::osmesa {

class OsmesaScreen : public QPlatformScreen {
 public:
  QRect geometry() const override { return {0, 0, 1920, 1080}; }
  int depth() const override { return 32; }
  QImage::Format format() const override { return QImage::Format_ARGB32_Premultiplied; }
  QString name() const override { return QStringLiteral("osmesa"); }
  QDpi logicalDpi() const override { return {96.0, 96.0}; }
};

class OsmesaIntegration : public QPlatformIntegration {
 public:
  OsmesaIntegration();
  ~OsmesaIntegration() override;

  void initialize() override;
  bool hasCapability(Capability cap) const override;
  QPlatformWindow* createPlatformWindow(QWindow* window) const override;
  QPlatformBackingStore* createPlatformBackingStore(QWindow* window) const override;
  QPlatformOpenGLContext* createPlatformOpenGLContext(QOpenGLContext* context) const override;
  QPlatformOffscreenSurface* createPlatformOffscreenSurface(QOffscreenSurface* s) const override;
  QAbstractEventDispatcher* createEventDispatcher() const override;
  QPlatformFontDatabase* fontDatabase() const override { return fonts_.get(); }
  QOpenGLContext::OpenGLModuleType openGLModuleType() override { return QOpenGLContext::LibGL; }
  /// xcb's theme without a desktop session ("generic"): widgets get the fonts, style and so
  /// the layout they have under X, so a window laid out here is the window under Xvfb.
  QStringList themeNames() const override;
  QPlatformTheme* createPlatformTheme(const QString& name) const override;

 private:
  std::unique_ptr<QPlatformFontDatabase> fonts_;
  OsmesaScreen* screen_ = nullptr;  // owned by QWindowSystemInterface once added
};

}  // namespace vizir::osmesa
