#include "ui/map/curvature_tip.hpp"

#include <QLineF>
#include <algorithm>
#include <cmath>

#include "ui/map/map_model.hpp"
#include "ui/map/map_view.hpp"

namespace vizir::ui {
namespace {

double distanceToSegment(const QPointF& p, const QPointF& a, const QPointF& b) {
  const QPointF d = b - a;
  const double l2 = QPointF::dotProduct(d, d);
  const double t = l2 > 0.0 ? std::clamp(QPointF::dotProduct(p - a, d) / l2, 0.0, 1.0) : 0.0;
  return QLineF(p, a + t * d).length();
}

}  // namespace

QString curvatureTip(const MapView& v, const MapModel& m, const QPointF& pos, double radius_px) {
  const double lon_c = v.toGeo(pos).lon_deg;
  double best = radius_px;
  QString text;
  for (int k = 0; k < static_cast<int>(m.mission().routes.size()); ++k) {
    const auto& marks = m.curvatureMarks(k);
    if (!marks) continue;
    const std::vector<LatLonDeg> pts = m.pointsOf(k);
    // Longitudes taken near the cursor's, consecutive points unwrapped.
    std::vector<QPointF> s;
    double lon = pts.empty() ? 0.0 : pts[0].lon_deg - 360.0 * std::round((pts[0].lon_deg - lon_c) / 360.0);
    for (size_t i = 0; i < pts.size(); ++i) {
      if (i > 0) {
        double d = pts[i].lon_deg - pts[i - 1].lon_deg;
        d -= 360.0 * std::round(d / 360.0);
        lon += d;
      }
      s.push_back(v.toScreen(pts[i].lat_deg, lon));
    }
    for (size_t i = 0; i < marks->spans.size() && i + 1 < s.size(); ++i) {
      const double d = distanceToSegment(pos, s[i], s[i + 1]);
      if (d > best) continue;
      best = d;
      const CurvatureSpan& c = marks->spans[i];
      const std::string& name = m.mission().routes[k].name;
      text = QStringLiteral("%1, points %2-%3: curvature %4 1/m, limit %5 1/m (000 eq 12, range %6 km)%7")
                 .arg(name.empty() ? QStringLiteral("route %1").arg(k) : QString::fromStdString(name))
                 .arg(i)
                 .arg(i + 1)
                 .arg(c.max_curvature_1_m, 0, 'g', 3)
                 .arg(marks->limit_1_m, 0, 'g', 3)
                 .arg(marks->range_m * 1e-3, 0, 'f', 0)
                 .arg(c.beyond ? QStringLiteral(": beyond the limit") : QString());
    }
  }
  return text;
}

}  // namespace vizir::ui
