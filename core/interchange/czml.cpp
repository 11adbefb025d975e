#include "core/interchange/czml.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

namespace vizir {
namespace {

using Json = nlohmann::ordered_json;

// RGBA 0-255 of a verdict (the colours of the map's and the 3D view's legend).
Json verdictRgba(SmearVerdict v, int alpha) {
  switch (v) {
    case SmearVerdict::Pass: return Json::array({40, 170, 60, alpha});
    case SmearVerdict::Marginal: return Json::array({230, 180, 30, alpha});
    case SmearVerdict::Fail: break;
  }
  return Json::array({210, 40, 40, alpha});
}

Json solid(const Json& rgba) { return {{"solidColor", {{"color", {{"rgba", rgba}}}}}}; }

Json degrees(const std::vector<GeoTimePoint>& pts, double h_m) {
  Json out = Json::array();
  for (const GeoTimePoint& p : pts) out.insert(out.end(), {p.lon_deg, p.lat_deg, h_m});
  return out;
}

/// A line on the ground through `pts` (geodesic arcs between them), `width` pixels wide.
Json groundPolyline(const std::vector<GeoTimePoint>& pts, int width, const Json& material) {
  return {{"positions", {{"cartographicDegrees", degrees(pts, 0.0)}}},
          {"width", width},
          {"arcType", "GEODESIC"},
          {"clampToGround", true},
          {"material", material}};
}

std::string interval(const MissionScene& s, double t0_s, double t1_s) {
  return sceneUtc(s, t0_s) + "/" + sceneUtc(s, t1_s);
}

}  // namespace

std::string czmlDocument(const MissionScene& s) {
  Json doc = Json::array();
  const std::string epoch = sceneUtc(s, 0.0);
  const std::string span = interval(s, s.t0_s, s.t1_s);
  doc.push_back({{"id", "document"},
                 {"name", s.name},
                 {"version", "1.0"},
                 {"clock",
                  {{"interval", span},
                   {"currentTime", sceneUtc(s, s.t0_s)},
                   {"multiplier", 10},
                   {"range", "LOOP_STOP"},
                   {"step", "SYSTEM_CLOCK_MULTIPLIER"}}}});

  Json position = Json::array(), orientation = Json::array();
  for (const TimedPosition& p : s.positions)
    position.insert(position.end(), {p.t_s, p.r_eci_m.x(), p.r_eci_m.y(), p.r_eci_m.z()});
  for (const TimedAttitude& a : s.attitudes) {
    const Eigen::Quaterniond& q = a.q_ecef_from_body;
    orientation.insert(orientation.end(), {a.t_s, q.x(), q.y(), q.z(), q.w()});
  }
  Json satellite = {
      {"id", "satellite"},
      {"name", s.name + " spacecraft"},
      {"availability", span},
      {"position",
       {{"epoch", epoch},
        {"referenceFrame", "INERTIAL"},
        {"interpolationAlgorithm", "LAGRANGE"},
        {"interpolationDegree", 5},
        {"cartesian", position}}},
      {"orientation",
       {{"epoch", epoch}, {"interpolationAlgorithm", "LINEAR"}, {"interpolationDegree", 1},
        {"unitQuaternion", orientation}}},
      {"point", {{"pixelSize", 8}, {"color", {{"rgba", {255, 255, 255, 255}}}}}},
      {"label", {{"text", s.name}, {"pixelOffset", {{"cartesian2", {12, 0}}}}, {"scale", 0.5}}}};
  if (s.orbit_period_s > 0.0)
    satellite["path"] = {{"leadTime", 0.5 * s.orbit_period_s},
                         {"trailTime", 0.5 * s.orbit_period_s},
                         {"resolution", 60},
                         {"width", 1},
                         {"material", solid({200, 200, 255, 160})}};
  doc.push_back(satellite);

  doc.push_back({{"id", "ground_track"},
                 {"name", "Ground track"},
                 {"polyline", groundPolyline(s.ground_track, 1, solid({255, 255, 255, 140}))}});

  for (const RouteScene& r : s.routes) {
    const std::string id = "route_" + std::to_string(r.route_index);
    const std::string verdict = std::isnan(r.max_smear_px) ? "a sight misses the Earth"
                                                           : verdictName(smearVerdict(r.max_smear_px));
    char description[160];
    std::snprintf(description, sizeof description, "/routes/%d, %.1f s, worst smear %.3g px (%s)",
                  r.route_index, r.t1_s - r.t0_s, r.max_smear_px, verdict.c_str());
    doc.push_back({{"id", id},
                   {"name", r.label()},
                   {"description", description},
                   {"polyline", groundPolyline(r.trace, 3, solid({0, 200, 255, 255}))}});
    for (size_t k = 0; k < r.swath.size(); ++k) {
      const SwathChunk& c = r.swath[k];
      std::vector<GeoTimePoint> ring = c.left;
      ring.insert(ring.end(), c.right.rbegin(), c.right.rend());
      char text[160];
      std::snprintf(text, sizeof text, "array %d, %.1f-%.1f s: worst smear %.3g px (%s)", c.array, c.t0_s,
                    c.t1_s, c.max_smear_px, std::isnan(c.max_smear_px) ? "a sight misses" : verdictName(c.verdict));
      doc.push_back({{"id", id + "_swath_" + std::to_string(k)},
                     {"name", r.label() + " swath"},
                     {"parent", id},
                     {"description", text},
                     {"availability", interval(s, c.t0_s, s.t1_s)},
                     {"polygon",
                      {{"positions", {{"cartographicDegrees", degrees(ring, 0.0)}}},
                       {"arcType", "GEODESIC"},
                       {"material", solid(verdictRgba(c.verdict, 150))}}}});
    }
  }

  for (size_t k = 0; k < s.slews.size(); ++k) {
    const SlewScene& sl = s.slews[k];
    char text[120];
    std::snprintf(text, sizeof text, "slew from route %d to route %d, %.1f s", sl.from_route, sl.to_route,
                  sl.t1_s - sl.t0_s);
    doc.push_back({{"id", "slew_" + std::to_string(k)},
                   {"name", "Slew " + std::to_string(k)},
                   {"description", text},
                   {"availability", interval(s, sl.t0_s, sl.t1_s)},
                   {"polyline", groundPolyline(sl.sub_satellite, 2,
                                               {{"polylineDash", {{"color", {{"rgba", {255, 140, 0, 255}}}}}}})}});
  }
  // One packet a line: small, and a reader can still see the structure.
  std::string text = "[\n";
  for (size_t k = 0; k < doc.size(); ++k) text += doc[k].dump() + (k + 1 < doc.size() ? ",\n" : "\n");
  return text + "]\n";
}

}  // namespace vizir
