#include "tests/render/pixel_probe.hpp"

#include <algorithm>
#include <cmath>

namespace vizir::render::test {
namespace {

template <class F>
void around(const QImage& img, const Eigen::Vector2d& px, int half, F f) {
  const int cx = int(std::floor(px.x())), cy = int(std::floor(px.y()));
  for (int y = std::max(0, cy - half); y <= std::min(img.height() - 1, cy + half); ++y)
    for (int x = std::max(0, cx - half); x <= std::min(img.width() - 1, cx + half); ++x) {
      const QRgb c = img.pixel(x, y);
      f(Pixel{qRed(c), qGreen(c), qBlue(c)});
    }
}

}  // namespace

double meanLuminance(const QImage& img, const Eigen::Vector2d& px, int half) {
  double sum = 0;
  int n = 0;
  around(img, px, half, [&](Pixel c) { sum += 0.299 * c.r + 0.587 * c.g + 0.114 * c.b, ++n; });
  return n ? sum / n : 0.0;
}

bool anyNear(const QImage& img, const Eigen::Vector2d& px, int half,
             const std::function<bool(Pixel)>& pred) {
  bool found = false;
  around(img, px, half, [&](Pixel c) { found = found || pred(c); });
  return found;
}

Eigen::Vector2d centroid(const QImage& img, const std::function<bool(Pixel)>& pred) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  int n = 0;
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x) {
      const QRgb c = img.pixel(x, y);
      if (pred(Pixel{qRed(c), qGreen(c), qBlue(c)})) sum += Eigen::Vector2d(x + 0.5, y + 0.5), ++n;
    }
  return n ? Eigen::Vector2d(sum / n) : Eigen::Vector2d(-1, -1);
}

}  // namespace vizir::render::test

namespace vizir::render::test {

double distanceToNearest(const QImage& img, const Eigen::Vector2d& px,
                         const std::function<bool(Pixel)>& pred) {
  double best = 1e9;
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x) {
      const QRgb c = img.pixel(x, y);
      if (pred(Pixel{qRed(c), qGreen(c), qBlue(c)}))
        best = std::min(best, (Eigen::Vector2d(x + 0.5, y + 0.5) - px).norm());
    }
  return best;
}

}  // namespace vizir::render::test
