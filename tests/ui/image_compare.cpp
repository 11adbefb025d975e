#include "tests/ui/image_compare.hpp"

#include <QDir>
#include <QFileInfo>
#include <algorithm>
#include <cstdlib>

namespace vizir::ui::test {

ImageDifference compareImages(const QImage& a0, const QImage& b0, int threshold) {
  ImageDifference d;
  if (a0.size() != b0.size()) return d;
  d.sameSize = true;
  const QImage a = a0.convertToFormat(QImage::Format_RGB32);
  const QImage b = b0.convertToFormat(QImage::Format_RGB32);
  double sum = 0.0;
  long over = 0;
  for (int y = 0; y < a.height(); ++y) {
    const QRgb* pa = reinterpret_cast<const QRgb*>(a.constScanLine(y));
    const QRgb* pb = reinterpret_cast<const QRgb*>(b.constScanLine(y));
    for (int x = 0; x < a.width(); ++x) {
      const int dr = std::abs(qRed(pa[x]) - qRed(pb[x]));
      const int dg = std::abs(qGreen(pa[x]) - qGreen(pb[x]));
      const int db = std::abs(qBlue(pa[x]) - qBlue(pb[x]));
      sum += dr + dg + db;
      if (std::max({dr, dg, db}) > threshold) ++over;
    }
  }
  const double n = double(a.width()) * a.height();
  d.meanAbs = sum / (3.0 * n);
  d.fractionOver = over / n;
  return d;
}

QString checkAgainstReference(const QImage& actual, const QString& referencePath,
                              double maxMeanAbs, double maxFractionOver) {
  if (qEnvironmentVariableIntValue("VIZIR_UPDATE_REFERENCE") == 1) {
    QDir().mkpath(QFileInfo(referencePath).absolutePath());
    return actual.save(referencePath, "PNG") ? QString() : QStringLiteral("cannot write ") + referencePath;
  }
  QImage ref;
  if (!ref.load(referencePath))
    return QStringLiteral("no reference %1 (run with VIZIR_UPDATE_REFERENCE=1 to make it)").arg(referencePath);
  const ImageDifference d = compareImages(actual, ref);
  const QString saved = QFileInfo(referencePath).completeBaseName() + QStringLiteral(".actual.png");
  if (!d.sameSize) {
    actual.save(saved);
    return QStringLiteral("size %1x%2, reference %3x%4")
        .arg(actual.width()).arg(actual.height()).arg(ref.width()).arg(ref.height());
  }
  qInfo("image difference: mean %.3f / 255, %.4f %% of pixels over threshold", d.meanAbs,
        100.0 * d.fractionOver);
  if (d.meanAbs <= maxMeanAbs && d.fractionOver <= maxFractionOver) return QString();
  actual.save(saved);
  return QStringLiteral("differs from %1: mean %2 (max %3), %4 of pixels over (max %5); saved %6")
      .arg(referencePath).arg(d.meanAbs).arg(maxMeanAbs).arg(d.fractionOver).arg(maxFractionOver)
      .arg(QFileInfo(saved).absoluteFilePath());
}

}  // namespace vizir::ui::test
