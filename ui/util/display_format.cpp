#include "ui/util/display_format.hpp"

#include <QStringList>

namespace vizir::ui {

QString formatNumber(double v) { return QString::number(v, 'g', 12); }

QString formatWithUnit(double v, const char* unit) {
  return formatNumber(v) + QChar(' ') + QString::fromUtf8(unit);
}

QString formatVec3(const Vec3d& v, const char* unit) {
  return QStringLiteral("[%1, %2, %3] %4")
      .arg(formatNumber(v[0]), formatNumber(v[1]), formatNumber(v[2]), QString::fromUtf8(unit));
}

QString formatMat3(const Mat3d& m, const char* unit) {
  QStringList rows;
  for (const auto& r : m)
    rows << QStringLiteral("[%1, %2, %3]").arg(formatNumber(r[0]), formatNumber(r[1]), formatNumber(r[2]));
  return QStringLiteral("[%1] %2").arg(rows.join(QStringLiteral(", ")), QString::fromUtf8(unit));
}

QString formatLatLon(const LatLonDeg& p) {
  return QStringLiteral("%1°, %2°").arg(formatNumber(p.lat_deg), formatNumber(p.lon_deg));
}

}  // namespace vizir::ui
