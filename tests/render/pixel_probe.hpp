// Reading rendered pixels around a projected point (tests only).
#pragma once

#include <Eigen/Core>
#include <QImage>
#include <functional>

namespace vizir::render::test {

struct Pixel {
  int r, g, b;
};

/// Mean luminance (0..255) of the (2 half + 1)^2 pixels around `px`, clipped to the image.
double meanLuminance(const QImage& img, const Eigen::Vector2d& px, int half);
/// Whether a pixel within `half` of `px` satisfies `pred`.
bool anyNear(const QImage& img, const Eigen::Vector2d& px, int half,
             const std::function<bool(Pixel)>& pred);
/// Distance (pixels) from `px` to the nearest pixel satisfying `pred` (1e9 when none).
double distanceToNearest(const QImage& img, const Eigen::Vector2d& px,
                         const std::function<bool(Pixel)>& pred);
/// Centre of the pixels satisfying `pred` ((-1, -1) when none).
Eigen::Vector2d centroid(const QImage& img, const std::function<bool(Pixel)>& pred);

}  // namespace vizir::render::test
