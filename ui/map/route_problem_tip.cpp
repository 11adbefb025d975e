#include "ui/map/route_problem_tip.hpp"

#include <QLineF>
#include <QStringList>
#include <algorithm>
#include <cmath>

#include "ui/map/map_model.hpp"
#include "ui/map/map_view.hpp"

namespace vizir::ui {

QString routeProblemTip(const MapView& v, const MapModel& m, const QPointF& pos, double radius_px) {
  const ComputeResult* r = m.result().get();
  if (!r || r->mission.routes.size() != m.mission().routes.size()) return {};
  const double lon_c = v.toGeo(pos).lon_deg;
  double best = radius_px;
  QString text;
  for (int k = 0; k < static_cast<int>(r->routes.size()); ++k) {
    const RouteOutcome& o = r->routes[static_cast<size_t>(k)];
    if (o.error.empty() && o.warnings.empty()) continue;
    const std::vector<LatLonDeg> pts = m.pointsOf(k);
    double d = 1e300;
    QPointF prev;
    for (size_t i = 0; i < pts.size(); ++i) {
      const double lon = pts[i].lon_deg - 360.0 * std::round((pts[i].lon_deg - lon_c) / 360.0);
      const QPointF q = v.toScreen(pts[i].lat_deg, lon);
      d = std::min(d, QLineF(pos, q).length());
      if (i > 0) {  // distance to the segment from the previous point
        const QPointF s = q - prev;
        const double l2 = QPointF::dotProduct(s, s);
        const double t = l2 > 0.0 ? std::clamp(QPointF::dotProduct(pos - prev, s) / l2, 0.0, 1.0) : 0.0;
        d = std::min(d, QLineF(pos, prev + t * s).length());
      }
      prev = q;
    }
    if (d > best) continue;
    best = d;
    QStringList lines;
    if (!o.error.empty()) lines << QObject::tr("No answer: %1").arg(QString::fromStdString(o.error));
    for (const std::string& w : o.warnings) lines << QObject::tr("Warning: %1").arg(QString::fromStdString(w));
    text = lines.join(QChar('\n'));
  }
  return text;
}

}  // namespace vizir::ui
