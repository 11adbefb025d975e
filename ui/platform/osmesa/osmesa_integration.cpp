#include "ui/platform/osmesa/osmesa_integration.hpp"

#include <QOpenGLContext>
#include <QtGui/private/qgenericunixeventdispatcher_p.h>
#include <QtGui/private/qgenericunixfontdatabase_p.h>
#include <QtGui/private/qgenericunixthemes_p.h>
#include <QImage>
#include <QPainter>
#include <QWindow>
#include <qpa/qplatformbackingstore.h>
#include <qpa/qwindowsysteminterface.h>

#include "ui/platform/osmesa/osmesa_context.hpp"
#include "ui/platform/osmesa/osmesa_surfaces.hpp"

namespace vizir::osmesa {
namespace {

/// Widgets paint into a QImage; nothing shows it, so flushing is a no-op. (QRasterBackingStore
/// would do, but its type info is not exported from QtGui.)
class OsmesaBackingStore : public QPlatformBackingStore {
 public:
  using QPlatformBackingStore::QPlatformBackingStore;
  QPaintDevice* paintDevice() override { return &image_; }
  void flush(QWindow*, const QRegion&, const QPoint&) override {}
  void resize(const QSize& size, const QRegion&) override {
    const qreal dpr = window()->devicePixelRatio();
    const QSize px = size * dpr;
    if (image_.size() != px) {
      image_ = QImage(px, QImage::Format_ARGB32_Premultiplied);
      image_.setDevicePixelRatio(dpr);
    }
  }
  void beginPaint(const QRegion& region) override {
    if (!image_.hasAlphaChannel()) return;
    QPainter p(&image_);
    p.setCompositionMode(QPainter::CompositionMode_Source);
    for (const QRect& r : region) p.fillRect(r, Qt::transparent);
  }
  QImage toImage() const override { return image_; }

 private:
  QImage image_;
};

}  // namespace

// QGenericUnixTheme::themeNames() asks the integration's services for the desktop (we have none):
// a batch run has no desktop session anyway, where xcb picks "generic" too.
QStringList OsmesaIntegration::themeNames() const { return {QStringLiteral("generic")}; }

QPlatformTheme* OsmesaIntegration::createPlatformTheme(const QString& name) const {
  return QGenericUnixTheme::createUnixTheme(name);
}

OsmesaIntegration::OsmesaIntegration() : fonts_(std::make_unique<QGenericUnixFontDatabase>()) {}

OsmesaIntegration::~OsmesaIntegration() {
  if (screen_) QWindowSystemInterface::handleScreenRemoved(screen_);
}

void OsmesaIntegration::initialize() {
  screen_ = new OsmesaScreen;
  QWindowSystemInterface::handleScreenAdded(screen_);
}

bool OsmesaIntegration::hasCapability(Capability cap) const {
  switch (cap) {
    case ThreadedPixmaps:
    case OpenGL:
    case ThreadedOpenGL:
    case MultipleWindows:
    case NonFullScreenWindows:
    case RasterGLSurface:
      return true;
    default:
      return QPlatformIntegration::hasCapability(cap);
  }
}

QPlatformWindow* OsmesaIntegration::createPlatformWindow(QWindow* window) const {
  return new OsmesaWindow(window);
}

QPlatformBackingStore* OsmesaIntegration::createPlatformBackingStore(QWindow* window) const {
  return new OsmesaBackingStore(window);
}

QPlatformOpenGLContext* OsmesaIntegration::createPlatformOpenGLContext(QOpenGLContext* c) const {
  auto* share = c->shareHandle() ? static_cast<OsmesaContext*>(c->shareHandle()) : nullptr;
  return new OsmesaContext(c->format(), share);
}

QPlatformOffscreenSurface* OsmesaIntegration::createPlatformOffscreenSurface(
    QOffscreenSurface* s) const {
  return new OsmesaOffscreenSurface(s);
}

QAbstractEventDispatcher* OsmesaIntegration::createEventDispatcher() const {
  return createUnixEventDispatcher();
}

}  // namespace vizir::osmesa
