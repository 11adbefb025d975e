// The optional "targets" and "imaging" sections of a scenario, and targets read from GeoJSON
//: defaults, round trip, and every bad value named by its JSON pointer.
#include <gtest/gtest.h>

#include <algorithm>

#include "core/mission/mission_json.hpp"
#include "core/mission/targets_geojson.hpp"
#include "tests/core/mission/mission_test_util.hpp"

namespace vizir {
namespace {

using test::baseScenario;
using test::errorsOf;

bool hasMessage(const std::vector<std::string>& messages, const std::string& part) {
  return std::any_of(messages.begin(), messages.end(),
                     [&](const std::string& m) { return m.find(part) != std::string::npos; });
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& m : v) s += m + "\n";
  return s;
}

TEST(TargetsSection, AbsentSectionsStayAbsentAndTheDefaultsApply) {
  const Mission m = parseMission(baseScenario().dump(), "m.json");
  EXPECT_TRUE(m.targets.empty());
  EXPECT_FALSE(m.imaging);
  EXPECT_EQ(ImagingSpec{}.min_sun_elevation_deg, 10.0);
  EXPECT_EQ(ImagingSpec{}.strip_length_km, 20.0);
  const std::string text = missionToJson(m);
  EXPECT_EQ(text.find("\"targets\""), std::string::npos);
  EXPECT_EQ(text.find("\"imaging\""), std::string::npos);
}

TEST(TargetsSection, PointsAndAreasRoundTripExactly) {
  auto j = baseScenario();
  j["imaging"] = {{"min_sun_elevation_deg", 15.5}};
  j["targets"] = nlohmann::ordered_json::parse(R"([
    {"name": "Paris", "priority": 3, "point_deg": [48.85, 2.35]},
    {"name": "field", "polygon_deg": [[55.5, 37.2], [55.5, 37.9], [55.9, 37.9]]}])");
  const Mission m = parseMission(j.dump(), "m.json");
  ASSERT_EQ(m.targets.size(), 2u);
  EXPECT_EQ(m.targets[0].kind, TargetKind::Point);
  EXPECT_EQ(m.targets[0].priority, 3);
  EXPECT_EQ(m.targets[0].point_deg.lat_deg, 48.85);
  EXPECT_EQ(m.targets[1].kind, TargetKind::Area);
  EXPECT_EQ(m.targets[1].priority, 0);
  EXPECT_EQ(m.targets[1].polygon_deg.size(), 3u);
  ASSERT_TRUE(m.imaging);
  EXPECT_EQ(m.imaging->min_sun_elevation_deg, 15.5);
  EXPECT_EQ(m.imaging->strip_length_km, 20.0);
  const std::string text = missionToJson(m);
  EXPECT_EQ(missionToJson(parseMission(text, "again.json")), text);
}

TEST(TargetsSection, BadValuesAreNamedByTheirPointers) {
  auto j = baseScenario();
  j["imaging"] = {{"min_sun_elevation_deg", 95.0}, {"strip_length_km", 0.0}, {"strip_km", 1}};
  j["targets"] = nlohmann::ordered_json::parse(R"([
    {"name": "a", "point_deg": [91.0, 0.0]},
    {"name": "a", "priority": -1, "point_deg": [10.0, 0.0]},
    {"name": "b", "point_deg": [1, 2], "polygon_deg": [[1, 2], [3, 4], [5, 6]]},
    {"priority": 1, "polygon_deg": [[1, 2], [3, 4]]},
    {"name": "", "point_deg": [0, 0], "size": 3},
    {"name": "c"}])");
  const auto e = errorsOf(j.dump());
  const std::string all = joined(e);
  EXPECT_TRUE(hasMessage(e, "m.json: /imaging/min_sun_elevation_deg: elevation 95 is outside [-90, 90]")) << all;
  EXPECT_TRUE(hasMessage(e, "m.json: /imaging/strip_length_km: length 0 is outside (0, 1000]")) << all;
  EXPECT_TRUE(hasMessage(e, "m.json: /imaging/strip_km: unknown key")) << all;
  EXPECT_TRUE(hasMessage(e, "m.json: /targets/0/point_deg: latitude 91 is outside [-90, 90]")) << all;
  EXPECT_TRUE(hasMessage(e, "m.json: /targets/1/name: target name \"a\" is also target 0's")) << all;
  EXPECT_TRUE(hasMessage(e, "m.json: /targets/1/priority: priority -1 is outside [0, 1000]")) << all;
  EXPECT_TRUE(hasMessage(e, "m.json: /targets/2/polygon_deg: a target is a point (point_deg) or an area")) << all;
  EXPECT_TRUE(hasMessage(e, "m.json: /targets/3/name: required key \"name\" is missing")) << all;
  EXPECT_TRUE(hasMessage(e, "m.json: /targets/3/polygon_deg: an area target needs at least 3 points, got 2")) << all;
  EXPECT_TRUE(hasMessage(e, "m.json: /targets/4/size: unknown key")) << all;
  EXPECT_TRUE(hasMessage(e, "m.json: /targets/4/name: a target needs a non-empty name")) << all;
  EXPECT_TRUE(hasMessage(e, "m.json: /targets/5: a target needs point_deg (a point) or polygon_deg (an area)")) << all;
}

TEST(TargetsGeoJson, PointsAndPolygonsWithNamesAndPriorities) {
  const auto t = parseTargetsGeoJson(R"({"type": "FeatureCollection", "name": "sites", "features": [
    {"type": "Feature", "properties": {"name": "Paris", "priority": 2, "colour": "red"},
     "geometry": {"type": "Point", "coordinates": [2.35, 48.85]}},
    {"type": "Feature", "id": 7, "properties": {"name": "field"},
     "geometry": {"type": "Polygon", "coordinates": [[[37.2, 55.5], [37.9, 55.5], [37.9, 55.9], [37.2, 55.5]]]}}]})",
                                     "t.geojson");
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[0].name, "Paris");
  EXPECT_EQ(t[0].priority, 2);
  EXPECT_EQ(t[0].point_deg.lat_deg, 48.85);  // GeoJSON gives longitude first
  EXPECT_EQ(t[0].point_deg.lon_deg, 2.35);
  EXPECT_EQ(t[1].kind, TargetKind::Area);
  ASSERT_EQ(t[1].polygon_deg.size(), 3u);  // the closing position is dropped
  EXPECT_EQ(t[1].polygon_deg[2].lat_deg, 55.9);
}

std::vector<std::string> geoErrors(const std::string& text) {
  try {
    parseTargetsGeoJson(text, "t.geojson");
  } catch (const ScenarioError& e) {
    return e.messages();
  }
  return {};
}

TEST(TargetsGeoJson, EveryProblemNamesTheFileAndTheFeature) {
  const auto e = geoErrors(R"({"type": "FeatureCollection", "features": [
    {"type": "Feature", "properties": {"name": "a"}, "geometry": {"type": "LineString", "coordinates": [[0, 0], [1, 1]]}},
    {"type": "Feature", "properties": {}, "geometry": {"type": "Point", "coordinates": [0, 0]}},
    {"type": "Feature", "properties": {"name": "c", "priority": 1.5}, "geometry": {"type": "Point", "coordinates": [0]}},
    {"type": "Feature", "properties": {"name": "d"}, "geometry": {"type": "Polygon", "coordinates": [[[0, 0], [1, 0], [1, 1], [0, 1]]]}},
    {"type": "Feature", "properties": {"name": "e"}, "geometry": null}]})");
  const std::string all = joined(e);
  EXPECT_TRUE(hasMessage(e, "t.geojson: /features/0/geometry/type: geometry type \"LineString\" is not a target")) << all;
  EXPECT_TRUE(hasMessage(e, "t.geojson: /features/1/properties: a target needs a \"name\"")) << all;
  EXPECT_TRUE(hasMessage(e, "t.geojson: /features/2/properties/priority:")) << all;
  EXPECT_TRUE(hasMessage(e, "t.geojson: /features/2/geometry/coordinates: expected a position")) << all;
  EXPECT_TRUE(hasMessage(e, "t.geojson: /features/3/geometry/coordinates/0: a linear ring needs at least 4 positions")) << all;
  EXPECT_TRUE(hasMessage(e, "t.geojson: /features/4/geometry: a target needs a geometry")) << all;
  // Value rules at the feature's own pointers, once the structure is right.
  const auto v = geoErrors(R"({"type": "FeatureCollection", "features": [
    {"type": "Feature", "properties": {"name": "a"}, "geometry": {"type": "Point", "coordinates": [0, 95]}},
    {"type": "Feature", "properties": {"name": "a"}, "geometry": {"type": "Point", "coordinates": [0, 5]}}]})");
  EXPECT_TRUE(hasMessage(v, "t.geojson: /features/0/geometry/coordinates: latitude 95 is outside [-90, 90]")) << joined(v);
  EXPECT_TRUE(hasMessage(v, "t.geojson: /features/1/properties/name: target name \"a\" is also target 0's")) << joined(v);
  EXPECT_TRUE(hasMessage(geoErrors("{\"type\": \"FeatureCollection\", \"features\": [}"), "t.geojson: line 1, column"));
  EXPECT_TRUE(hasMessage(geoErrors(R"({"type": "Topology"})"), "t.geojson: /type: expected a GeoJSON FeatureCollection"));
  EXPECT_TRUE(hasMessage(geoErrors(R"({"type": "FeatureCollection", "features": []})"), "t.geojson: /features: the file has no target"));
}

}  // namespace
}  // namespace vizir
