#include "ui/render/scene_renderer.hpp"

#include <QElapsedTimer>
#include <QEventLoop>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QSurfaceFormat>
#include <QTimer>
#include <Qt3DCore/QAspectEngine>
#include <Qt3DCore/QEntity>
#include <Qt3DRender/QCamera>
#include <Qt3DRender/QCameraSelector>
#include <Qt3DRender/QClearBuffers>
#include <Qt3DRender/QRenderAspect>
#include <Qt3DRender/QRenderCapture>
#include <Qt3DRender/QRenderSettings>
#include <Qt3DRender/QRenderSurfaceSelector>
#include <Qt3DRender/QRenderTarget>
#include <Qt3DRender/QRenderTargetOutput>
#include <Qt3DRender/QRenderTargetSelector>
#include <Qt3DRender/QTexture>
#include <Qt3DRender/QViewport>

#include "ui/render/scene3d.hpp"

namespace vizir::render {

using namespace Qt3DRender;

void prepareRenderEnvironment() {
  qputenv("QT3D_RENDERER", "opengl");
  QSurfaceFormat f;
  f.setRenderableType(QSurfaceFormat::OpenGL);
  f.setProfile(QSurfaceFormat::CoreProfile);
  f.setVersion(3, 3);
  // Not forward-compatible (what xcb's GLX asks for without this): there glLineWidth > 1 is an
  // error, so the window drew 1-pixel lines where osmesa drew the scene's 1.5 and 2.5 px ones.
  f.setOption(QSurfaceFormat::DeprecatedFunctions);
  f.setDepthBufferSize(24);
  f.setStencilBufferSize(8);
  QSurfaceFormat::setDefaultFormat(f);
}

struct SceneRenderer::Impl {
  QOffscreenSurface surface;
  Qt3DCore::QAspectEngine engine;
  Qt3DCore::QEntity* root = nullptr;
  QCamera* camera = nullptr;
  QRenderCapture* capture = nullptr;
  QTexture2D *colour = nullptr, *depth = nullptr;
  std::unique_ptr<Scene3D> scene;
  bool busy = false, warmed = false;
  bool pump_queued = false;  // one chain of frames at a time
  std::function<void()> pending;  // the latest async request waiting for the current one
};

SceneRenderer::SceneRenderer(QSize size, QObject* parent)
    : QObject(parent), d_(std::make_unique<Impl>()), size_(size) {
  d_->surface.setFormat(QSurfaceFormat::defaultFormat());
  d_->surface.create();
  // Manual run mode: each processFrame() runs one frame of the aspects when we ask for it
  // (the automatic loop ticks on a timer and added ~90 ms of latency per captured frame,
  // measured at 160x90 where the pixels cost nothing).
  d_->engine.setRunMode(Qt3DCore::QAspectEngine::Manual);
  d_->engine.registerAspect(new QRenderAspect());
  d_->root = new Qt3DCore::QEntity;

  auto* settings = new QRenderSettings(d_->root);
  settings->setRenderPolicy(QRenderSettings::Always);
  auto* surface_selector = new QRenderSurfaceSelector(settings);
  surface_selector->setSurface(&d_->surface);
  auto* target_selector = new QRenderTargetSelector(surface_selector);
  auto* target = new QRenderTarget(target_selector);
  auto attach = [&](QRenderTargetOutput::AttachmentPoint point, QAbstractTexture::TextureFormat fmt) {
    auto* tex = new QTexture2D(target);
    tex->setFormat(fmt);
    tex->setSize(size.width(), size.height());
    tex->setGenerateMipMaps(false);
    auto* out = new QRenderTargetOutput(target);
    out->setAttachmentPoint(point);
    out->setTexture(tex);
    target->addOutput(out);
    return tex;
  };
  d_->colour = attach(QRenderTargetOutput::Color0, QAbstractTexture::RGBA8_UNorm);
  d_->depth = attach(QRenderTargetOutput::Depth, QAbstractTexture::D24);
  target_selector->setTarget(target);
  auto* viewport = new QViewport(target_selector);
  viewport->setNormalizedRect(QRectF(0, 0, 1, 1));
  auto* clear = new QClearBuffers(viewport);
  clear->setBuffers(QClearBuffers::ColorDepthBuffer);
  clear->setClearColor(QColor(2, 2, 8));
  auto* camera_selector = new QCameraSelector(clear);
  d_->camera = new QCamera(d_->root);
  camera_selector->setCamera(d_->camera);
  d_->capture = new QRenderCapture(camera_selector);
  settings->setActiveFrameGraph(surface_selector);
  d_->root->addComponent(settings);

  d_->scene = std::make_unique<Scene3D>(d_->root);
  d_->engine.setRootEntity(Qt3DCore::QEntityPtr(d_->root));
}

SceneRenderer::~SceneRenderer() = default;

void SceneRenderer::resize(QSize size) {
  if (size == size_) return;
  size_ = size;
  d_->colour->setSize(size.width(), size.height());
  d_->depth->setSize(size.width(), size.height());
}

void SceneRenderer::renderAsync(const SceneState& scene, const ViewSpec& view,
                                std::function<void(QImage)> done) {
  if (d_->busy) {  // keep only the newest request
    d_->pending = [this, scene, view, done]() { renderAsync(scene, view, done); };
    return;
  }
  d_->busy = true;
  d_->scene->update(scene, view, double(size_.width()) / size_.height(), d_->camera);
  QRenderCaptureReply* reply = d_->capture->requestCapture(QRect(QPoint(), size_));
  // Frames start from the event loop, never from inside one: a request made in `done` (the
  // capture's completed signal, emitted while Qt 3D processes a frame) would re-enter it.
  if (!d_->pump_queued) {
    d_->pump_queued = true;
    QTimer::singleShot(0, this, &SceneRenderer::pump);
  }
  connect(reply, &QRenderCaptureReply::completed, this, [this, reply, done]() {
    QImage img = reply->image().convertToFormat(QImage::Format_RGB32);
    reply->deleteLater();
    d_->busy = false;
    done(std::move(img));
    if (d_->pending) {
      auto next = std::move(d_->pending);
      d_->pending = nullptr;
      next();
    }
  });
}

void SceneRenderer::pump() {  // frames until the capture completed (its slot clears busy)
  d_->pump_queued = false;
  if (!d_->busy) return;
  d_->engine.processFrame();
  if (d_->busy && !d_->pump_queued) {
    d_->pump_queued = true;
    QTimer::singleShot(0, this, &SceneRenderer::pump);
  }
}

bool SceneRenderer::texturesSettled() const { return d_->scene->texturesSettled(); }

QImage SceneRenderer::render(const SceneState& scene, const ViewSpec& view) {
  // The Earth's images load asynchronously: the first frames are rendered until they are
  // uploaded, then once more (a frame drawn with them), so every frame returned is complete
  // whatever the machine's load (at most 30 s of waiting).
  QImage out;
  auto once = [&] {
    QEventLoop loop;
    renderAsync(scene, view, [&](QImage img) {
      out = std::move(img);
      loop.quit();
    });
    loop.exec();
  };
  once();
  if (!d_->warmed) {
    QElapsedTimer clock;
    clock.start();
    while (!d_->scene->texturesSettled() && clock.elapsed() < 30000) once();
    once();
    d_->warmed = true;
  }
  return out;
}

bool openGlAvailable() {
  QOffscreenSurface surface;
  surface.setFormat(QSurfaceFormat::defaultFormat());
  surface.create();
  QOpenGLContext ctx;
  ctx.setFormat(QSurfaceFormat::defaultFormat());
  return surface.isValid() && ctx.create() && ctx.makeCurrent(&surface);
}

QString SceneRenderer::glDescription() const {
  QOpenGLContext ctx;
  ctx.setFormat(QSurfaceFormat::defaultFormat());
  if (!ctx.create() || !ctx.makeCurrent(&d_->surface)) return QStringLiteral("no OpenGL context");
  auto* f = ctx.functions();
  const QString s = QString::fromLatin1(reinterpret_cast<const char*>(f->glGetString(0x1F01))) +
                    ", " + QString::fromLatin1(reinterpret_cast<const char*>(f->glGetString(0x1F02)));
  ctx.doneCurrent();
  return s;
}

}  // namespace vizir::render
