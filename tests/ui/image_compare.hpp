// Comparing a rendered picture with a stored reference, within a tolerance that absorbs
// antialiasing and font-hinting differences but not a missing layer or a moved route.
#pragma once

#include <QImage>
#include <QString>

namespace vizir::ui::test {

struct ImageDifference {
  bool sameSize = false;
  double meanAbs = 0.0;        ///< mean |difference| over pixels and RGB channels, 0..255
  double fractionOver = 0.0;   ///< pixels whose largest channel difference exceeds `threshold`
};

ImageDifference compareImages(const QImage& a, const QImage& b, int threshold = 48);

/// Compares `actual` with the PNG at `referencePath`. With VIZIR_UPDATE_REFERENCE=1 in the
/// environment it writes the reference instead (and passes). On failure it saves `actual` next
/// to the build's working directory as <name>.actual.png and returns a message; "" when within
/// tolerance.
QString checkAgainstReference(const QImage& actual, const QString& referencePath,
                              double maxMeanAbs, double maxFractionOver);

}  // namespace vizir::ui::test
