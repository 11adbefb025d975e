// Number and unit formatting shared by the read-only views: shortest exact-looking decimal
// (12 significant digits), a space, the unit.
#pragma once

#include <QString>

#include "core/mission/mission.hpp"

namespace vizir::ui {

QString formatNumber(double v);
/// `unit` is UTF-8 ("µm", "N·m").
QString formatWithUnit(double v, const char* unit);
QString formatVec3(const Vec3d& v, const char* unit);
QString formatMat3(const Mat3d& m, const char* unit);
QString formatLatLon(const LatLonDeg& p);

}  // namespace vizir::ui
