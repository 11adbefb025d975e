// The osmesa platform plugin: a QOpenGLContext renders a known colour and reads it back; the
// reported format is the real one; plain widgets paint through its backing store.
#include <QGuiApplication>
#include <QLabel>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFramebufferObject>
#include <QOpenGLFunctions>
#include <gtest/gtest.h>

namespace {

bool onOsmesa() { return QGuiApplication::platformName() == QLatin1String("osmesa"); }

TEST(OsmesaPlatform, ContextClearsToAKnownColourAndReadsItBack) {
  if (!onOsmesa()) GTEST_SKIP() << "platform is " << QGuiApplication::platformName().toStdString();
  QOffscreenSurface surface;
  surface.create();
  QOpenGLContext ctx;
  ASSERT_TRUE(ctx.create());
  ASSERT_TRUE(ctx.makeCurrent(&surface));
  QOpenGLFunctions* f = ctx.functions();
  const std::string renderer = reinterpret_cast<const char*>(f->glGetString(GL_RENDERER));
  EXPECT_NE(renderer.find("llvmpipe"), std::string::npos) << renderer;
  // Reported format = the context's real one (3.3 core asked by default -> >= 3.3 core).
  EXPECT_GE(ctx.format().majorVersion() * 10 + ctx.format().minorVersion(), 33);
  EXPECT_EQ(ctx.format().profile(), QSurfaceFormat::CoreProfile);
  EXPECT_EQ(ctx.format().depthBufferSize(), 24);

  QOpenGLFramebufferObject fbo(64, 32, QOpenGLFramebufferObject::CombinedDepthStencil);
  ASSERT_TRUE(fbo.bind());
  f->glViewport(0, 0, 64, 32);
  f->glClearColor(0.2f, 0.6f, 1.0f, 1.0f);
  f->glClear(GL_COLOR_BUFFER_BIT);
  // A scissored second colour in the top-left quarter: checks orientation and placement too.
  f->glEnable(GL_SCISSOR_TEST);
  f->glScissor(0, 16, 32, 16);
  f->glClearColor(1.0f, 0.0f, 0.0f, 1.0f);
  f->glClear(GL_COLOR_BUFFER_BIT);
  f->glDisable(GL_SCISSOR_TEST);
  const QImage img = fbo.toImage();
  ctx.doneCurrent();
  ASSERT_EQ(img.size(), QSize(64, 32));
  const QColor c = img.pixelColor(60, 28);
  EXPECT_NEAR(c.red(), 51, 1);
  EXPECT_NEAR(c.green(), 153, 1);
  EXPECT_EQ(c.blue(), 255);
  EXPECT_EQ(img.pixelColor(5, 5), QColor(255, 0, 0));
}

TEST(OsmesaPlatform, WidgetsPaintAndGrab) {
  if (!onOsmesa()) GTEST_SKIP();
  QLabel label("Vizir");
  label.setStyleSheet("background: rgb(10, 200, 30); color: black;");
  label.resize(120, 40);
  label.show();
  const QImage img = label.grab().toImage();
  ASSERT_EQ(img.size(), QSize(120, 40));
  EXPECT_EQ(img.pixelColor(2, 2), QColor(10, 200, 30));
  int dark = 0;  // the text was drawn with fontconfig fonts
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x) dark += img.pixelColor(x, y).green() < 100;
  EXPECT_GT(dark, 20);
}

}  // namespace
