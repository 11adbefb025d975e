#include "ui/document/geojson_routes.hpp"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include "core/io/atomic_file.hpp"
#include "core/mission/mission_names.hpp"
#include "core/util/errors.hpp"
#include "ui/document/route_points.hpp"

namespace vizir::ui {
namespace {

QJsonArray lonLat(const LatLonDeg& p) { return QJsonArray{p.lon_deg, p.lat_deg}; }

QJsonArray lonLats(const std::vector<LatLonDeg>& pts) {
  QJsonArray a;
  for (const auto& p : pts) a.append(lonLat(p));
  return a;
}

QJsonValue geometryOf(const RouteSpec& r) {
  const std::vector<LatLonDeg> pts = routePoints(r);
  switch (r.kind) {
    case RouteKind::Orthodromic:
    case RouteKind::Curve:
      return QJsonObject{{"type", "LineString"}, {"coordinates", lonLats(pts)}};
    case RouteKind::Area: {
      std::vector<LatLonDeg> ring = pts;
      if (!ring.empty()) ring.push_back(ring.front());
      return QJsonObject{{"type", "Polygon"}, {"coordinates", QJsonArray{lonLats(ring)}}};
    }
    case RouteKind::Stereo:
      return QJsonObject{{"type", "Point"}, {"coordinates", lonLat(r.target_deg)}};
    case RouteKind::Track: return QJsonValue::Null;
  }
  return QJsonValue::Null;
}

[[noreturn]] void fail(const QString& label, const QString& path, const QString& what) {
  throw InputError((label + QStringLiteral(": ") + path + QStringLiteral(": ") + what).toStdString());
}

LatLonDeg readPosition(const QJsonValue& v, const QString& label, const QString& path) {
  const QJsonArray a = v.toArray();
  if (!v.isArray() || a.size() < 2 || !a[0].isDouble() || !a[1].isDouble())
    fail(label, path, QStringLiteral("a position must be [lon, lat] numbers"));
  const LatLonDeg p{a[1].toDouble(), a[0].toDouble()};
  if (p.lat_deg < -90 || p.lat_deg > 90) fail(label, path, QStringLiteral("latitude %1 is outside [-90, 90]").arg(p.lat_deg));
  if (p.lon_deg < -180 || p.lon_deg > 180) fail(label, path, QStringLiteral("longitude %1 is outside [-180, 180]").arg(p.lon_deg));
  return p;
}

std::vector<LatLonDeg> readPositions(const QJsonValue& v, const QString& label, const QString& path) {
  if (!v.isArray()) fail(label, path, QStringLiteral("expected an array of positions"));
  std::vector<LatLonDeg> out;
  const QJsonArray a = v.toArray();
  for (int i = 0; i < a.size(); ++i) out.push_back(readPosition(a[i], label, path + QStringLiteral("/%1").arg(i)));
  return out;
}

double number(const QJsonObject& o, const char* key, double fallback, const QString& label,
              const QString& path) {
  if (!o.contains(QLatin1String(key))) return fallback;
  if (!o[QLatin1String(key)].isDouble()) fail(label, path + QStringLiteral("/") + key, QStringLiteral("expected a number"));
  return o[QLatin1String(key)].toDouble();
}

}  // namespace

QByteArray routesToGeoJson(const std::vector<RouteSpec>& routes) {
  QJsonArray features;
  for (const RouteSpec& r : routes) {
    QJsonObject props{{"kind", toString(r.kind)}, {"law", toString(r.law)}, {"start_s", r.start_s},
                      {"name", QString::fromStdString(r.name)}, {"reference_array", r.reference_array}};
    if (r.duration_s) props["duration_s"] = *r.duration_s;
    if (r.kind == RouteKind::Track) {
      props["start_roll_deg"] = r.start_roll_deg;
      props["start_pitch_deg"] = r.start_pitch_deg;
      if (r.start_yaw_deg) props["start_yaw_deg"] = *r.start_yaw_deg;
    }
    if (r.kind == RouteKind::Orthodromic || r.kind == RouteKind::Curve) props["height_m"] = r.height_m;
    if (r.kind == RouteKind::Area) props["strip_overlap"] = r.strip_overlap;
    if (r.kind == RouteKind::Stereo) props["convergence_deg"] = r.convergence_deg;
    features.append(QJsonObject{{"type", "Feature"}, {"geometry", geometryOf(r)}, {"properties", props}});
  }
  return QJsonDocument(QJsonObject{{"type", "FeatureCollection"}, {"features", features}})
      .toJson(QJsonDocument::Indented);
}

std::vector<RouteSpec> routesFromGeoJson(const QByteArray& text, const QString& label) {
  QJsonParseError err{};
  const QJsonDocument d = QJsonDocument::fromJson(text, &err);
  if (err.error != QJsonParseError::NoError)
    fail(label, QStringLiteral("offset %1").arg(err.offset), err.errorString());
  const QJsonObject root = d.object();
  if (root[QLatin1String("type")].toString() != QLatin1String("FeatureCollection") ||
      !root[QLatin1String("features")].isArray())
    fail(label, QStringLiteral("/"), QStringLiteral("expected a FeatureCollection with \"features\""));
  std::vector<RouteSpec> out;
  const QJsonArray features = root[QLatin1String("features")].toArray();
  for (int i = 0; i < features.size(); ++i) {
    const QString fp = QStringLiteral("/features/%1").arg(i);
    const QJsonObject f = features[i].toObject();
    const QJsonObject props = f[QLatin1String("properties")].toObject();
    const QJsonValue gv = f[QLatin1String("geometry")];
    const QJsonObject g = gv.toObject();
    const QString type = g[QLatin1String("type")].toString();
    const QJsonValue coords = g[QLatin1String("coordinates")];
    RouteSpec r;
    if (props.contains(QLatin1String("kind"))) {
      const auto k = routeKindFromString(props[QLatin1String("kind")].toString().toStdString());
      if (!k) fail(label, fp + QStringLiteral("/properties/kind"), QStringLiteral("unknown route kind"));
      r.kind = *k;
    } else if (type == QLatin1String("LineString")) {
      r.kind = coords.toArray().size() == 2 ? RouteKind::Orthodromic : RouteKind::Curve;
    } else if (type == QLatin1String("Polygon")) {
      r.kind = RouteKind::Area;
    } else if (type == QLatin1String("Point")) {
      r.kind = RouteKind::Stereo;
    } else {
      fail(label, fp + QStringLiteral("/geometry"), QStringLiteral("expected LineString, Polygon or Point"));
    }
    const QString gp = fp + QStringLiteral("/geometry/coordinates");
    switch (r.kind) {
      case RouteKind::Orthodromic:
      case RouteKind::Curve:
        if (type != QLatin1String("LineString")) fail(label, fp + QStringLiteral("/geometry"), QStringLiteral("a path route needs a LineString"));
        r.points_deg = readPositions(coords, label, gp);
        break;
      case RouteKind::Area: {
        if (type != QLatin1String("Polygon")) fail(label, fp + QStringLiteral("/geometry"), QStringLiteral("an area route needs a Polygon"));
        std::vector<LatLonDeg> ring = readPositions(coords.toArray().first(), label, gp + QStringLiteral("/0"));
        if (ring.size() > 1 && ring.front().lat_deg == ring.back().lat_deg &&
            ring.front().lon_deg == ring.back().lon_deg)
          ring.pop_back();
        r.polygon_deg = ring;
        break;
      }
      case RouteKind::Stereo:
        if (type != QLatin1String("Point")) fail(label, fp + QStringLiteral("/geometry"), QStringLiteral("a stereo route needs a Point"));
        r.target_deg = readPosition(coords, label, gp);
        break;
      case RouteKind::Track: break;
    }
    r.law = defaultLaw(r.kind);
    if (props.contains(QLatin1String("law"))) {
      const auto l = lawFromString(props[QLatin1String("law")].toString().toStdString());
      if (!l) fail(label, fp + QStringLiteral("/properties/law"), QStringLiteral("unknown law"));
      r.law = *l;
    }
    const QString pp = fp + QStringLiteral("/properties");
    r.name = props[QLatin1String("name")].toString().toStdString();
    r.start_s = number(props, "start_s", 0.0, label, pp);
    if (props.contains(QLatin1String("duration_s"))) r.duration_s = number(props, "duration_s", 0.0, label, pp);
    r.reference_array = static_cast<int>(number(props, "reference_array", 0, label, pp));
    r.start_roll_deg = number(props, "start_roll_deg", 0.0, label, pp);
    r.start_pitch_deg = number(props, "start_pitch_deg", 0.0, label, pp);
    if (props.contains(QLatin1String("start_yaw_deg"))) r.start_yaw_deg = number(props, "start_yaw_deg", 0.0, label, pp);
    r.height_m = number(props, "height_m", 0.0, label, pp);
    r.strip_overlap = number(props, "strip_overlap", r.strip_overlap, label, pp);
    r.convergence_deg = number(props, "convergence_deg", r.convergence_deg, label, pp);
    out.push_back(r);
  }
  return out;
}

void saveGeoJsonRoutes(const Mission& m, const QString& path) {
  writeFileAtomic(path.toStdString(), routesToGeoJson(m.routes).toStdString());
}

std::vector<RouteSpec> loadGeoJsonRoutes(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) throw InputError((path + QStringLiteral(": cannot read: ") + f.errorString()).toStdString());
  return routesFromGeoJson(f.readAll(), path);
}

}  // namespace vizir::ui
