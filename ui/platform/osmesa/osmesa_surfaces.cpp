#include "ui/platform/osmesa/osmesa_surfaces.hpp"

#include <QWindow>
#include <atomic>
#include <qpa/qwindowsysteminterface.h>

namespace vizir::osmesa {

unsigned char* SurfaceBuffer::pixels(QSize size) {
  size = size.expandedTo({1, 1});
  if (size != size_) {
    size_ = size;
    pixels_.assign(size_t(size.width()) * size.height() * 4, 0);
  }
  return pixels_.data();
}

QImage SurfaceBuffer::toImage() const {
  if (pixels_.empty()) return {};
  const QImage img(pixels_.data(), size_.width(), size_.height(), size_.width() * 4,
                   QImage::Format_RGBA8888);
  return img.mirrored();  // OSMesa's row 0 is the bottom row; mirrored() copies
}

namespace {
std::atomic<WId> g_next_id{1};
}

OsmesaWindow::OsmesaWindow(QWindow* window) : QPlatformWindow(window), id_(g_next_id++) {
  if (window->geometry().isEmpty()) setGeometry(QRect(0, 0, 640, 480));
}

void OsmesaWindow::setGeometry(const QRect& rect) {
  QPlatformWindow::setGeometry(rect);
  QWindowSystemInterface::handleGeometryChange(window(), rect);
  if (window()->isVisible())
    QWindowSystemInterface::handleExposeEvent(window(), QRect(QPoint(), rect.size()));
}

void OsmesaWindow::setVisible(bool visible) {
  QPlatformWindow::setVisible(visible);
  const QRect r = visible ? QRect(QPoint(), geometry().size()) : QRect();
  QWindowSystemInterface::handleExposeEvent(window(), r);
  QWindowSystemInterface::flushWindowSystemEvents();
}

void OsmesaWindow::requestActivateWindow() {
  QWindowSystemInterface::handleWindowActivated(window(), Qt::ActiveWindowFocusReason);
}

QSize OsmesaWindow::pixelSize() const {
  return geometry().size() * window()->devicePixelRatio();
}

}  // namespace vizir::osmesa
