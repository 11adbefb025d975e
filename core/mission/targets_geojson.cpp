#include "core/mission/targets_geojson.hpp"

#include "core/mission/mission_detail.hpp"
#include "core/mission/mission_json.hpp"

namespace vizir {
namespace {

using namespace mission_detail;

/// One GeoJSON position [lon, lat(, alt)] as a LatLonDeg.
bool readPosition(const Json& v, const std::string& path, Diagnostics& d, LatLonDeg& out) {
  if (!v.is_array() || v.size() < 2 || v.size() > 3) {
    d.add(path, "expected a position [longitude, latitude], got " +
                    (v.is_array() ? "an array of " + std::to_string(v.size()) + " elements"
                                  : describeType(v)));
    return false;
  }
  double lon = 0.0, lat = 0.0, alt = 0.0;
  bool ok = readNumber(v[0], childPath(path, 0), d, lon);
  ok = readNumber(v[1], childPath(path, 1), d, lat) && ok;
  if (v.size() == 3) ok = readNumber(v[2], childPath(path, 2), d, alt) && ok;
  if (ok) out = {lat, lon};
  return ok;
}

void readGeometry(const Json& g, const std::string& path, Diagnostics& d, TargetSpec& t) {
  if (!g.is_object()) {
    d.add(path, "expected a geometry object (Point or Polygon), got " + describeType(g));
    return;
  }
  const auto type = g.find("type");
  const auto coords = g.find("coordinates");
  std::string kind;
  if (type == g.end()) {
    d.add(path, "the geometry has no \"type\" (expected Point or Polygon)");
    return;
  }
  if (!readString(*type, childPath(path, "type"), d, kind)) return;
  if (kind != "Point" && kind != "Polygon") {
    d.add(childPath(path, "type"), "geometry type \"" + kind + "\" is not a target (expected Point or Polygon)");
    return;
  }
  const std::string cpath = childPath(path, "coordinates");
  if (coords == g.end()) {
    d.add(path, "the " + kind + " has no \"coordinates\"");
    return;
  }
  if (kind == "Point") {
    t.kind = TargetKind::Point;
    readPosition(*coords, cpath, d, t.point_deg);
    return;
  }
  t.kind = TargetKind::Area;
  if (!coords->is_array() || coords->empty()) {
    d.add(cpath, "expected an array of linear rings, got " +
                     (coords->is_array() ? std::string("an empty array") : describeType(*coords)));
    return;
  }
  if (coords->size() > 1)
    d.add(childPath(cpath, 1), "a polygon with holes is not an area target (give its outer ring only)");
  const Json& ring = (*coords)[0];
  const std::string rpath = childPath(cpath, 0);
  if (!ring.is_array()) {
    d.add(rpath, "expected a linear ring (an array of positions), got " + describeType(ring));
    return;
  }
  std::vector<LatLonDeg> pts;
  for (size_t j = 0; j < ring.size(); ++j) {
    LatLonDeg p;
    if (!readPosition(ring[j], childPath(rpath, j), d, p)) return;
    pts.push_back(p);
  }
  // RFC 7946 §3.1.6: a ring has at least four positions, the last equal to the first.
  if (pts.size() < 4 || pts.front().lat_deg != pts.back().lat_deg ||
      pts.front().lon_deg != pts.back().lon_deg) {
    d.add(rpath, "a linear ring needs at least 4 positions, the last equal to the first (RFC 7946 3.1.6)");
    return;
  }
  pts.pop_back();
  t.polygon_deg = pts;
}

void readFeature(const Json& f, const std::string& path, Diagnostics& d, TargetSpec& t) {
  if (!f.is_object()) {
    d.add(path, "expected a Feature object, got " + describeType(f));
    return;
  }
  const auto type = f.find("type");
  std::string kind;
  if (type == f.end() || !type->is_string() || (kind = type->get<std::string>()) != "Feature") {
    d.add(childPath(path, "type"), "expected \"type\": \"Feature\"");
    return;
  }
  const auto props = f.find("properties");
  const std::string ppath = childPath(path, "properties");
  if (props == f.end() || !props->is_object()) {
    d.add(ppath, "a target needs properties with its \"name\"");
  } else {
    const auto name = props->find("name");
    if (name == props->end())
      d.add(ppath, "a target needs a \"name\"");
    else
      readString(*name, childPath(ppath, "name"), d, t.name);
    const auto priority = props->find("priority");
    if (priority != props->end() && !priority->is_null())
      readInteger(*priority, childPath(ppath, "priority"), d, t.priority);
  }
  const auto geometry = f.find("geometry");
  if (geometry == f.end() || geometry->is_null())
    d.add(childPath(path, "geometry"), "a target needs a geometry (Point or Polygon)");
  else
    readGeometry(*geometry, childPath(path, "geometry"), d, t);
}

std::vector<std::string> formatted(const std::string& label, const Diagnostics& d) {
  std::vector<std::string> out;
  for (const auto& e : d.entries) out.push_back(formatMessage(label, e));
  return out;
}

}  // namespace

std::vector<TargetSpec> parseTargetsGeoJson(const std::string& text, const std::string& file_label) {
  Diagnostics d;
  Json doc;
  if (!parseJsonDocument(text, doc, d)) throw ScenarioError(formatted(file_label, d));
  std::vector<TargetSpec> targets;
  std::vector<std::string> base;  // each target's feature pointer
  const auto type = doc.is_object() ? doc.find("type") : doc.end();
  const std::string kind = doc.is_object() && type != doc.end() && type->is_string() ? type->get<std::string>() : "";
  if (kind == "FeatureCollection") {
    const auto features = doc.find("features");
    if (features == doc.end() || !features->is_array()) {
      d.add("/features", "a FeatureCollection needs an array \"features\"");
    } else {
      targets.resize(features->size());
      for (size_t i = 0; i < features->size(); ++i) {
        base.push_back(childPath("/features", i));
        readFeature((*features)[i], base.back(), d, targets[i]);
      }
    }
  } else if (kind == "Feature") {
    targets.resize(1);
    base.push_back("");
    readFeature(doc, "", d, targets[0]);
  } else {
    d.add("/type", "expected a GeoJSON FeatureCollection or Feature of Point and Polygon targets");
  }
  if (d.entries.empty()) {
    if (targets.empty()) d.add("/features", "the file has no target");
    validateTargets(targets, [&](size_t i, const char* field) {
      const std::string f = field;
      if (f == "name" || f == "priority") return base[i] + "/properties/" + f;
      if (f == "point") return base[i] + "/geometry/coordinates";
      if (f == "polygon") return base[i] + "/geometry/coordinates/0";
      return base[i];
    }, d);
  }
  if (!d.entries.empty()) throw ScenarioError(formatted(file_label, d));
  return targets;
}

std::vector<TargetSpec> loadTargetsGeoJson(const std::string& path) {
  return parseTargetsGeoJson(mission_detail::readInputText(path), path);
}

}  // namespace vizir
