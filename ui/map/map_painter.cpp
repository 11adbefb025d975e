#include "ui/map/map_painter.hpp"

#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>

#include "ui/map/map_model.hpp"
#include "ui/map/map_view.hpp"
#include "ui/map/map_wrap.hpp"
#include "ui/map/targets_layer.hpp"

namespace vizir::ui {
namespace {

const QColor kOcean(24, 52, 92);
const QColor kNight(0, 0, 20, 110);
const QColor kGraticule(255, 255, 255, 60);
const QColor kTrack(235, 235, 235, 200);
const QColor kRoute(255, 210, 40);
const QColor kRouteBad(230, 40, 40);
const QColor kSelected(80, 255, 120);
const QColor kTrace(40, 230, 255);
const QColor kSwath(40, 230, 255, 70);
const QColor kFootprint(255, 60, 220);
const QColor kWindow(60, 220, 90, 150);

void drawBackground(QPainter& p, const MapView& v, const MapModel& m) {
  p.fillRect(QRectF(QPointF(0, 0), v.size()), QColor(8, 8, 16));
  forEachCopy(p, v, -180, 180, [&] {
    const QRectF r(v.toScreen(90, -180), v.toScreen(-90, 180));
    if (m.dayImage().isNull())
      p.fillRect(r, kOcean);
    else
      p.drawImage(r, m.dayImage());
  });
}

double graticuleStep(const MapView& v) {
  for (double s : {0.5, 1.0, 2.0, 5.0, 10.0, 15.0, 30.0})
    if (s / v.degPerPx() >= 70.0) return s;
  return 30.0;
}

void drawGraticule(QPainter& p, const MapView& v) {
  const double step = graticuleStep(v);
  p.setPen(QPen(kGraticule, 1));
  QFont f = p.font();
  f.setPointSizeF(7.5);
  p.setFont(f);
  forEachCopy(p, v, -180, 180, [&] {
    for (double lon = -180; lon <= 180 + 1e-9; lon += step) {
      p.drawLine(v.toScreen(90, lon), v.toScreen(-90, lon));
      if (lon < 180) p.drawText(v.toScreen(-90, lon) + QPointF(3, -4), QString::number(lon) + "°");
    }
    for (double lat = -90; lat <= 90 + 1e-9; lat += step) {
      p.drawLine(v.toScreen(lat, -180), v.toScreen(lat, 180));
      if (std::abs(lat) < 90) p.drawText(v.toScreen(lat, -180) + QPointF(3, -3), QString::number(lat) + "°");
    }
  });
}

/// Night side: where the Sun's elevation is negative; terminator latitude at each longitude from
/// tan(lat) = -cos(lon - lon_s) / tan(lat_s) (spherical Earth, no refraction).
void drawNight(QPainter& p, const MapView& v, const GeoDeg& sun) {
  double lat_s = sun.lat_deg;
  if (std::abs(lat_s) < 1e-3) lat_s = lat_s < 0 ? -1e-3 : 1e-3;
  const double tan_s = std::tan(lat_s * M_PI / 180.0);
  QPolygonF poly;
  for (double lon = -180.0; lon <= 180.0 + 1e-9; lon += 1.0) {
    const double lat = std::atan(-std::cos((lon - sun.lon_deg) * M_PI / 180.0) / tan_s) * 180.0 / M_PI;
    poly << v.toScreen(lat, lon);
  }
  const double pole = lat_s > 0 ? -90.0 : 90.0;  // the pole in polar night
  poly << v.toScreen(pole, 180.0) << v.toScreen(pole, -180.0);
  p.setPen(Qt::NoPen);
  p.setBrush(kNight);
  forEachCopy(p, v, -180, 180, [&] { p.drawPolygon(poly); });
  const Unwrapped s = unwrap(v, std::vector<GeoDeg>{sun}, [](const GeoDeg& g) { return g.lat_deg; },
                             [](const GeoDeg& g) { return g.lon_deg; });
  p.setPen(QPen(QColor(120, 80, 0), 1.5));
  p.setBrush(QColor(255, 220, 60));
  forEachCopy(p, v, s.lon_min, s.lon_max, [&] { p.drawEllipse(s.poly.first(), 6, 6); });
}

void drawGroundTrack(QPainter& p, const MapView& v, const ComputeResult& r, double t_s) {
  if (r.ground_track.size() < 2) return;
  const Unwrapped u = unwrapGeo(v, r.ground_track);
  QFont f = p.font();
  f.setPointSizeF(7.5);
  p.setFont(f);
  forEachCopy(p, v, u.lon_min, u.lon_max, [&] {
    p.setPen(QPen(kTrack, 1.2, Qt::DashLine));
    p.setBrush(Qt::NoBrush);
    p.drawPolyline(u.poly);
    // Ticks every 60 s, labelled every 300 s.
    p.setPen(QPen(kTrack, 1.2));
    for (size_t i = 0; i < r.ground_track.size(); ++i) {
      const double t = r.ground_track[i].t_s;
      if (std::abs(std::remainder(t, 60.0)) > 1e-6) continue;
      p.drawEllipse(u.poly[static_cast<int>(i)], 2, 2);
      if (std::abs(std::remainder(t, 300.0)) < 1e-6)
        p.drawText(u.poly[static_cast<int>(i)] + QPointF(5, 3), QString::number(t, 'f', 0) + " s");
    }
  });
  // The spacecraft now: interpolated along the track.
  if (t_s < r.ground_track.front().t_s || t_s > r.ground_track.back().t_s) return;
  const auto it = std::lower_bound(r.ground_track.begin(), r.ground_track.end(), t_s,
                                   [](const GeoTimePoint& g, double t) { return g.t_s < t; });
  const int i = std::clamp(static_cast<int>(it - r.ground_track.begin()), 1,
                           static_cast<int>(r.ground_track.size()) - 1);
  const double w = (t_s - r.ground_track[i - 1].t_s) /
                   std::max(1e-9, r.ground_track[i].t_s - r.ground_track[i - 1].t_s);
  const QPointF now = u.poly[i - 1] + (u.poly[i] - u.poly[i - 1]) * std::clamp(w, 0.0, 1.0);
  forEachCopy(p, v, u.lon_min, u.lon_max, [&] {
    p.setPen(QPen(Qt::black, 1));
    p.setBrush(Qt::white);
    p.drawRect(QRectF(now - QPointF(4, 4), QSizeF(8, 8)));
  });
}

void drawSwathAndFootprint(QPainter& p, const MapView& v, const MapModel& m) {
  const ComputeResult& r = *m.result();
  const double t = m.time_s();
  for (const RouteOutcome& o : r.routes) {
    if (!o.guidance || t < o.t0_s) continue;
    for (const RouteGround& ground : o.ground)
    for (const SwathEdges& e : ground.arrays) {
      std::vector<GeoTimePoint> ring;
      for (const auto& q : e.left)
        if (q.t_s <= t) ring.push_back(q);
      const size_t n = ring.size();
      if (n < 2) continue;
      for (size_t i = n; i-- > 0;) ring.push_back(e.right[i]);
      const Unwrapped u = unwrapGeo(v, ring);
      p.setPen(Qt::NoPen);
      p.setBrush(kSwath);
      forEachCopy(p, v, u.lon_min, u.lon_max, [&] { p.drawPolygon(u.poly); });
    }
  }
  for (const auto& arr : m.footprint()) {
    if (arr.size() < 2) continue;
    const Unwrapped u = unwrapGeo(v, arr);
    p.setPen(QPen(kFootprint, 2.5, Qt::SolidLine, Qt::RoundCap));
    forEachCopy(p, v, u.lon_min, u.lon_max, [&] {
      p.drawPolyline(u.poly);
      p.drawEllipse(u.poly.first(), 2.5, 2.5);
      p.drawEllipse(u.poly.last(), 2.5, 2.5);
    });
  }
}

void drawTraces(QPainter& p, const MapView& v, const MapModel& m) {
  const ComputeResult& r = *m.result();
  const double limit = m.mission().spacecraft.max_off_nadir_deg;
  for (const RouteOutcome& o : r.routes)
  for (const RouteGround& ground : o.ground) {
    if (ground.trace.size() < 2) continue;
    const Unwrapped u = unwrapGeo(v, ground.trace);
    forEachCopy(p, v, u.lon_min, u.lon_max, [&] {
      for (int i = 1; i < u.poly.size(); ++i) {
        const bool bad = ground.off_nadir_deg[i] > limit;
        p.setPen(QPen(bad ? kRouteBad : kTrace, 2));
        p.drawLine(u.poly[i - 1], u.poly[i]);
      }
    });
  }
}

// The selected route's visibility windows: the ground track while it sees the route, thick
// and green, with its start and end times.
void drawVisibility(QPainter& p, const MapView& v, const MapModel& m) {
  const ComputeResult& r = *m.result();
  const auto& track = r.ground_track;
  if (track.size() < 2) return;
  auto at = [&](double t) {  // linear between the track's points
    const auto it = std::lower_bound(track.begin(), track.end(), t,
                                     [](const GeoTimePoint& g, double x) { return g.t_s < x; });
    const size_t i = std::clamp<size_t>(static_cast<size_t>(it - track.begin()), 1, track.size() - 1);
    const GeoTimePoint& a = track[i - 1];
    const GeoTimePoint& b = track[i];
    const double w = std::clamp((t - a.t_s) / std::max(1e-9, b.t_s - a.t_s), 0.0, 1.0);
    double dl = b.lon_deg - a.lon_deg;
    dl -= 360.0 * std::round(dl / 360.0);
    return GeoTimePoint{t, a.lat_deg + w * (b.lat_deg - a.lat_deg), a.lon_deg + w * dl};
  };
  QFont f = p.font();
  f.setPointSizeF(7.5);
  p.setFont(f);
  for (const TimeWindow& w : m.visibility().windows) {
    std::vector<GeoTimePoint> seg{at(w.t0_s)};
    for (const GeoTimePoint& g : track)
      if (g.t_s > w.t0_s && g.t_s < w.t1_s) seg.push_back(g);
    seg.push_back(at(w.t1_s));
    const Unwrapped u = unwrapGeo(v, seg);
    forEachCopy(p, v, u.lon_min, u.lon_max, [&] {
      p.setPen(QPen(kWindow, 6, Qt::SolidLine, Qt::FlatCap));
      p.setBrush(Qt::NoBrush);
      p.drawPolyline(u.poly);
      p.setPen(kWindow.lighter(130));
      p.drawText(u.poly.first() + QPointF(-40, -4), QString::number(w.t0_s, 'f', 0) + " s");
      p.drawText(u.poly.last() + QPointF(6, 10), QString::number(w.t1_s, 'f', 0) + " s");
    });
  }
}

void drawRoutes(QPainter& p, const MapView& v, const MapModel& m) {
  const ComputeResult* r = m.result().get();
  const int n = static_cast<int>(m.mission().routes.size());
  for (int k = 0; k < n; ++k) {
    const RouteSpec& spec = m.mission().routes[k];
    const std::vector<LatLonDeg> pts = m.pointsOf(k);
    if (pts.empty()) continue;
    // Red when the last computation found no guidance for the route (while the route list is
    // the one computed: after an insertion the indices wait for the recomputation).
    const bool bad = r && r->mission.routes.size() == m.mission().routes.size() &&
                     k < static_cast<int>(r->routes.size()) && !r->routes[k].error.empty();
    const bool sel = k == m.selectedRoute();
    const QColor c = bad ? kRouteBad : (sel ? kSelected : kRoute);
    Unwrapped u = unwrapGeo(v, pts);
    if (spec.kind == RouteKind::Area && pts.size() > 2) u.poly << u.poly.first();
    // While the route is edited (selected): each point coloured by its off-nadir angle during
    // the route's span, each segment by the worse of its ends.
    const auto& vis = m.visibility();
    const bool graded = sel && vis.route == k && vis.point_off_nadir_deg.size() == pts.size();
    const double limit = m.mission().spacecraft.max_off_nadir_deg;
    auto pointColour = [&](int i) {
      const int j = i % static_cast<int>(pts.size());
      return graded ? offNadirColour(vis.point_off_nadir_deg[j], limit) : c;
    };
    auto worse = [&](int i, int j) {
      const int a = i % static_cast<int>(pts.size()), b = j % static_cast<int>(pts.size());
      return pointColour(vis.point_off_nadir_deg[a] >= vis.point_off_nadir_deg[b] ? a : b);
    };
    // A curve route with a spline: each span drawn along it (unwrapped with the points, so the
    // spans continue across the antimeridian as the points do).
    const auto& marks = m.curvatureMarks(k);
    std::vector<QPolygonF> spans;
    if (marks && marks->spans.size() + 1 == pts.size()) {
      std::vector<LatLonDeg> all;
      for (const CurvatureSpan& s : marks->spans) all.insert(all.end(), s.path_deg.begin(), s.path_deg.end());
      const Unwrapped w = unwrapGeo(v, all);
      int at = 0;
      for (size_t i = 0; i < marks->spans.size(); ++i) {
        QPolygonF span = w.poly.mid(at, static_cast<int>(marks->spans[i].path_deg.size()));
        // Each span onto its own points' copy (its first sample is point i: the two differ by a
        // whole number of turns, whatever the spline did near a pole).
        span.translate(u.poly[static_cast<int>(i)].x() - span.first().x(), 0.0);
        spans.push_back(span);
        at += static_cast<int>(marks->spans[i].path_deg.size());
      }
      u.lon_min = std::min(u.lon_min, w.lon_min);  // a bulge past the points' longitudes is drawn
      u.lon_max = std::max(u.lon_max, w.lon_max);
    }
    auto segment = [&](int i) {  // span i, from point i to point i + 1
      if (i < static_cast<int>(spans.size())) p.drawPolyline(spans[i]);
      else p.drawLine(u.poly[i], u.poly[i + 1]);
    };
    forEachCopy(p, v, u.lon_min, u.lon_max, [&] {
      p.setPen(QPen(c, sel ? 2.5 : 2));
      p.setBrush(Qt::NoBrush);
      if (spec.kind == RouteKind::Stereo) {
        const QPointF q = u.poly.first();
        p.drawLine(q - QPointF(7, 7), q + QPointF(7, 7));
        p.drawLine(q - QPointF(7, -7), q + QPointF(7, -7));
      } else if (graded) {
        for (int i = 1; i < u.poly.size(); ++i) {
          p.setPen(QPen(worse(i - 1, i), 3));
          segment(i - 1);
        }
      } else if (!spans.empty()) {
        for (int i = 0; i + 1 < u.poly.size(); ++i) segment(i);
      } else {
        p.drawPolyline(u.poly);
      }
      // Spans of a curve route beyond 000 eq 12's curvature limit, over whatever colour.
      if (marks)
        for (int i = 0; i < static_cast<int>(marks->spans.size()) && i + 1 < u.poly.size(); ++i)
          if (marks->spans[i].beyond) {
            p.setPen(QPen(kCurvatureBad, 5, Qt::SolidLine, Qt::RoundCap));
            segment(i);
          }
      for (int i = 0; i < static_cast<int>(pts.size()); ++i) {
        const bool selPt = sel && i == m.selectedPoint();
        p.setPen(QPen(Qt::black, 1));
        p.setBrush(selPt ? Qt::white : pointColour(i));
        p.drawEllipse(u.poly[i], selPt ? 5.5 : 4.0, selPt ? 5.5 : 4.0);
      }
      const QString label = spec.name.empty() ? QStringLiteral("route %1").arg(k)
                                              : QString::fromStdString(spec.name);
      p.setPen(c);
      p.drawText(u.poly.first() + QPointF(8, -6), label);
    });
  }
}

void drawCaption(QPainter& p, const MapView& v, const MapModel& m) {
  QString text = QStringLiteral("t = %1 s").arg(m.time_s(), 0, 'f', 1);
  const QString bend = curvatureStatus(m);
  if (!bend.isEmpty()) text += QStringLiteral("   ") + bend;
  if (!m.dayImageProblem().isEmpty()) text += QStringLiteral("   ") + m.dayImageProblem();
  QFont f = p.font();
  f.setPointSizeF(9);
  p.setFont(f);
  const QRectF box(6, v.size().height() - 24, p.fontMetrics().horizontalAdvance(text) + 12, 18);
  p.setPen(Qt::NoPen);
  p.setBrush(QColor(0, 0, 0, 150));
  p.drawRect(box);
  p.setPen(Qt::white);
  p.drawText(box, Qt::AlignCenter, text);
}

}  // namespace

QString curvatureStatus(const MapModel& m) {
  const int n = static_cast<int>(m.mission().routes.size());
  auto bent = [&](int r) { return m.curvatureMarks(r) && m.curvatureMarks(r)->anyBeyond(); };
  int k = m.selectedRoute();
  for (int r = 0; r < n && !bent(k); ++r) k = r;
  if (!bent(k)) return {};
  const RouteCurvatureMarks& c = *m.curvatureMarks(k);
  const std::string& name = m.mission().routes[k].name;
  return QStringLiteral("%1: curvature %2 1/m > limit %3 1/m (000 eq 12)")
      .arg(name.empty() ? QStringLiteral("route %1").arg(k) : QString::fromStdString(name))
      .arg(c.spans[c.worstSpan()].max_curvature_1_m, 0, 'g', 3)
      .arg(c.limit_1_m, 0, 'g', 3);
}

QColor offNadirColour(double off_nadir_deg, double limit_deg) {
  if (off_nadir_deg > limit_deg) return kRouteBad;
  if (off_nadir_deg > kOffNadirAmberFraction * limit_deg) return QColor(240, 170, 30);
  return QColor(60, 200, 80);
}

void paintMap(QPainter& p, const MapView& v, const MapModel& m, const MapPaintOptions& o) {
  p.save();
  p.setClipRect(QRectF(QPointF(0, 0), v.size()));
  p.setRenderHint(QPainter::Antialiasing, true);
  p.setRenderHint(QPainter::SmoothPixmapTransform, true);
  drawBackground(p, v, m);
  if (o.night && m.subSolar()) drawNight(p, v, *m.subSolar());
  if (o.graticule) drawGraticule(p, v);
  if (m.result()) {
    if (o.groundTrack) drawGroundTrack(p, v, *m.result(), m.time_s());
    if (o.swath) drawSwathAndFootprint(p, v, m);
    drawTraces(p, v, m);
    if (o.groundTrack) drawVisibility(p, v, m);
  }
  drawRoutes(p, v, m);
  if (o.targets) drawTargets(p, v, m.mission().targets, m.targetStatuses());
  drawCaption(p, v, m);
  p.restore();
}

}  // namespace vizir::ui
