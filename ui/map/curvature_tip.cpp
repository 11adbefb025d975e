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
    for (size_t i = 0; i < marks->spans.size(); ++i) {
      // Distance to the span's spline (the drawn curve), longitudes unwrapped near the cursor's.
      const std::vector<LatLonDeg>& path = marks->spans[i].path_deg;
      if (path.size() < 2) continue;
      double lon = path[0].lon_deg - 360.0 * std::round((path[0].lon_deg - lon_c) / 360.0);
      QPointF prev = v.toScreen(path[0].lat_deg, lon);
      double d = 1e300;
      for (size_t j = 1; j < path.size(); ++j) {
        double dl = path[j].lon_deg - path[j - 1].lon_deg;
        dl -= 360.0 * std::round(dl / 360.0);
        lon += dl;
        const QPointF q = v.toScreen(path[j].lat_deg, lon);
        d = std::min(d, distanceToSegment(pos, prev, q));
        prev = q;
      }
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
