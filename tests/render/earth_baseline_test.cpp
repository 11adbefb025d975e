// The renderer benchmark's baseline (ui/render/osmesa_earth_baseline): plain OpenGL on OSMesa
// draws the scene's Earth with the scene's shaders: the sphere fills the middle of the frame,
// the corners stay the background, the lit side (the Sun toward +X of ECEF) is brighter than the
// night side, and the frame time is measured.
#include <gtest/gtest.h>

#include <QColor>

#include "ui/render/osmesa_earth_baseline.hpp"
#include "ui/render/scene3d.hpp"

namespace vizir::render {
namespace {

double luminance(const QImage& img, int x, int y) {
  const QColor c = img.pixelColor(x, y);
  return 0.2126 * c.redF() + 0.7152 * c.greenF() + 0.0722 * c.blueF();
}

TEST(EarthBaseline, DrawsTheLitEarthAndTimesIt) {
  const SceneTextures textures;
  const QImage day(textures.day), night(textures.night);
  ASSERT_FALSE(day.isNull());
  ASSERT_FALSE(night.isNull());
  const BaselineTiming t = osmesaEarthBaseline(QSize(320, 180), 4, day, night);
  EXPECT_EQ(t.frames, 4);
  EXPECT_GT(t.frame_ms, 0.0);
  EXPECT_NE(t.gl.find("llvmpipe"), std::string::npos) << t.gl;
  ASSERT_EQ(t.last.size(), QSize(320, 180));
  // Background in the corners (the clear colour 0, 0, 0.02), the Earth in the middle.
  EXPECT_LT(luminance(t.last, 2, 2), 0.02);
  EXPECT_LT(luminance(t.last, 317, 177), 0.02);
  double earth = 0.0;
  for (int x = 140; x < 180; ++x) earth = std::max(earth, luminance(t.last, x, 90));
  EXPECT_GT(earth, 0.05);
  // Lit and unlit parts differ: the brightest column band against the darkest (the Sun is
  // off to one side of the view, so the disc is shaded across).
  double brightest = 0.0, darkest = 1.0;
  for (int x = 110; x <= 210; x += 10) {
    double column = 0.0;
    for (int y = 60; y < 120; ++y) column += luminance(t.last, x, y) / 60.0;
    brightest = std::max(brightest, column), darkest = std::min(darkest, column);
  }
  EXPECT_GT(brightest, 1.3 * darkest + 0.02);
}

}  // namespace
}  // namespace vizir::render
