#include "ui/platform/osmesa/osmesa_context.hpp"

#include <GL/gl.h>
#include <QByteArray>
#include <vector>

#include "ui/platform/osmesa/osmesa_surfaces.hpp"

namespace vizir::osmesa {
namespace {

template <class F>
F proc(const char* name) {
  return reinterpret_cast<F>(OSMesaGetProcAddress(name));
}

// Core profile 3.3 or above unless a compatibility profile was asked for; llvmpipe answers 4.5.
OSMesaContext createContext(const QSurfaceFormat& f, OSMesaContext share) {
  const bool compat = f.profile() == QSurfaceFormat::CompatibilityProfile;
  const int major = compat ? f.majorVersion() : std::max(3, f.majorVersion());
  const int minor = compat ? f.minorVersion() : (f.majorVersion() > 3 ? f.minorVersion() : 3);
  const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA,
                         OSMESA_DEPTH_BITS, 24,
                         OSMESA_STENCIL_BITS, 8,
                         OSMESA_PROFILE, compat ? OSMESA_COMPAT_PROFILE : OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION, major,
                         OSMESA_CONTEXT_MINOR_VERSION, minor,
                         0};
  OSMesaContext c = OSMesaCreateContextAttribs(attribs, share);
  if (!c && !compat) {  // a Mesa without core OSMesa: fall back to whatever it offers
    const int fallback[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24,
                            OSMESA_STENCIL_BITS, 8, 0};
    c = OSMesaCreateContextAttribs(fallback, share);
  }
  return c;
}

}  // namespace

OsmesaContext::OsmesaContext(const QSurfaceFormat& requested, OsmesaContext* share) {
  context_ = createContext(requested, share ? share->context_ : nullptr);
  shared_ = share && context_;
  if (!context_) return;
  // The real format: query it on a scratch buffer (doc/rendering.md §3), then release the context.
  std::vector<unsigned char> scratch(4 * 4 * 4);
  OSMesaMakeCurrent(context_, scratch.data(), GL_UNSIGNED_BYTE, 4, 4);
  using GetIntegerv = void (*)(GLenum, GLint*);
  using GetString = const GLubyte* (*)(GLenum);
  auto getIntegerv = proc<GetIntegerv>("glGetIntegerv");
  auto getString = proc<GetString>("glGetString");
  GLint major = 2, minor = 1, mask = 0;
  const QByteArray version = reinterpret_cast<const char*>(getString(GL_VERSION));
  if (version.contains("Core Profile")) {
    getIntegerv(0x821B /*GL_MAJOR_VERSION*/, &major);
    getIntegerv(0x821C /*GL_MINOR_VERSION*/, &minor);
    getIntegerv(0x9126 /*GL_CONTEXT_PROFILE_MASK*/, &mask);
  } else {
    const int dot = version.indexOf('.');
    major = version.left(dot).toInt();
    minor = version.mid(dot + 1, 1).toInt();
  }
  format_.setRenderableType(QSurfaceFormat::OpenGL);
  format_.setVersion(major, minor);
  format_.setProfile((mask & 0x1) ? QSurfaceFormat::CoreProfile
                                  : (major >= 3 && minor >= 2 ? QSurfaceFormat::CompatibilityProfile
                                                              : QSurfaceFormat::NoProfile));
  format_.setRedBufferSize(8);
  format_.setGreenBufferSize(8);
  format_.setBlueBufferSize(8);
  format_.setAlphaBufferSize(8);
  format_.setDepthBufferSize(24);
  format_.setStencilBufferSize(8);
  format_.setSwapBehavior(QSurfaceFormat::SingleBuffer);
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
}

OsmesaContext::~OsmesaContext() {
  if (context_) OSMesaDestroyContext(context_);
}

bool OsmesaContext::makeCurrent(QPlatformSurface* surface) {
  auto* buffer = dynamic_cast<SurfaceBuffer*>(surface);
  if (!buffer || !context_) return false;
  const QSize size = buffer->pixelSize().expandedTo({1, 1});
  return OSMesaMakeCurrent(context_, buffer->pixels(size), GL_UNSIGNED_BYTE, size.width(),
                           size.height()) == GL_TRUE;
}

void OsmesaContext::doneCurrent() { OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0); }

QFunctionPointer OsmesaContext::getProcAddress(const char* name) {
  return reinterpret_cast<QFunctionPointer>(OSMesaGetProcAddress(name));
}

}  // namespace vizir::osmesa
