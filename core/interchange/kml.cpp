#include "core/interchange/kml.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/earth/ellipsoid.hpp"
#include "core/earth/constants.hpp"

namespace vizir {
namespace {

std::string escaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string coordinates(const std::vector<GeoTimePoint>& pts) {
  std::string out;
  char buf[64];
  for (const GeoTimePoint& p : pts) {
    std::snprintf(buf, sizeof buf, "%.9f,%.9f,0 ", p.lon_deg, p.lat_deg);
    out += buf;
  }
  if (!out.empty()) out.pop_back();
  return out;
}

std::string timeSpan(const MissionScene& s, double t0_s, double t1_s) {
  return "<TimeSpan><begin>" + sceneUtc(s, t0_s) + "</begin><end>" + sceneUtc(s, t1_s) + "</end></TimeSpan>";
}

// A chunk whose sight missed the Earth already has the Fail verdict (scene_export).
const char* styleOf(SmearVerdict v) {
  switch (v) {
    case SmearVerdict::Pass: return "#swath_pass";
    case SmearVerdict::Marginal: return "#swath_marginal";
    case SmearVerdict::Fail: break;
  }
  return "#swath_fail";
}

std::string lineString(const std::vector<GeoTimePoint>& pts) {
  return "<LineString><tessellate>1</tessellate><coordinates>" + coordinates(pts) +
         "</coordinates></LineString>";
}

}  // namespace

std::string kmlDocument(const MissionScene& s) {
  std::ostringstream k;
  k << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
       "<kml xmlns=\"http://www.opengis.net/kml/2.2\" xmlns:gx=\"http://www.google.com/kml/ext/2.2\">\n"
       "<Document>\n<name>"
    << escaped(s.name) << "</name>\n"
    << timeSpan(s, s.t0_s, s.t1_s) << "\n";
  // KML colours are aabbggrr.
  k << "<Style id=\"ground_track\"><LineStyle><color>8cffffff</color><width>1</width></LineStyle></Style>\n"
       "<Style id=\"route\"><LineStyle><color>ffffc800</color><width>3</width></LineStyle></Style>\n"
       "<Style id=\"slew\"><LineStyle><color>ff008cff</color><width>2</width></LineStyle></Style>\n"
       "<Style id=\"swath_pass\"><LineStyle><width>0</width></LineStyle><PolyStyle><color>963caa28</color></PolyStyle></Style>\n"
       "<Style id=\"swath_marginal\"><LineStyle><width>0</width></LineStyle><PolyStyle><color>961eb4e6</color></PolyStyle></Style>\n"
       "<Style id=\"swath_fail\"><LineStyle><width>0</width></LineStyle><PolyStyle><color>962828d2</color></PolyStyle></Style>\n";

  k << "<Placemark><name>Ground track</name><styleUrl>#ground_track</styleUrl>" << timeSpan(s, s.t0_s, s.t1_s)
    << lineString(s.ground_track) << "</Placemark>\n";

  // The satellite at its height above the mission's ellipsoid (absolute altitude, metres).
  k << "<Placemark><name>" << escaped(s.name) << " spacecraft</name><gx:Track><altitudeMode>absolute</altitudeMode>\n";
  const Ellipsoid& earth = s.plan->environment().ellipsoid();
  char buf[96];
  for (const TimedPosition& p : s.positions) k << "<when>" << sceneUtc(s, p.t_s) << "</when>";
  k << "\n";
  for (const TimedPosition& p : s.positions) {
    const Geodetic g = earth.toGeodetic(p.r_ecef_m);
    std::snprintf(buf, sizeof buf, "<gx:coord>%.9f %.9f %.3f</gx:coord>", g.lon_rad * kRadToDeg,
                  g.lat_rad * kRadToDeg, g.h_m);
    k << buf;
  }
  k << "\n</gx:Track></Placemark>\n";

  k << "<Folder><name>Routes</name>\n";
  for (const RouteScene& r : s.routes) {
    const std::string label = r.label();
    std::snprintf(buf, sizeof buf, "/routes/%d, %.1f s, worst smear %.3g px", r.route_index, r.t1_s - r.t0_s,
                  r.max_smear_px);
    k << "<Folder><name>" << escaped(label) << "</name><description>" << buf << "</description>\n"
      << "<Placemark><name>" << escaped(label) << "</name><styleUrl>#route</styleUrl>" << timeSpan(s, r.t0_s, r.t1_s)
      << lineString(r.trace) << "</Placemark>\n";
    for (const SwathChunk& c : r.swath) {
      std::vector<GeoTimePoint> ring = c.left;
      ring.insert(ring.end(), c.right.rbegin(), c.right.rend());
      ring.push_back(ring.front());  // KML rings are closed
      std::snprintf(buf, sizeof buf, "array %d, %.1f-%.1f s: worst smear %.3g px", c.array, c.t0_s, c.t1_s,
                    c.max_smear_px);
      k << "<Placemark><name>swath</name><description>" << buf << "</description><styleUrl>"
        << styleOf(c.verdict) << "</styleUrl>" << timeSpan(s, c.t0_s, s.t1_s)
        << "<Polygon><tessellate>1</tessellate><outerBoundaryIs><LinearRing><coordinates>" << coordinates(ring)
        << "</coordinates></LinearRing></outerBoundaryIs></Polygon></Placemark>\n";
    }
    k << "</Folder>\n";
  }
  k << "</Folder>\n<Folder><name>Slews</name>\n";
  for (size_t i = 0; i < s.slews.size(); ++i) {
    const SlewScene& sl = s.slews[i];
    std::snprintf(buf, sizeof buf, "slew from route %d to route %d, %.1f s", sl.from_route, sl.to_route,
                  sl.t1_s - sl.t0_s);
    k << "<Placemark><name>Slew " << i << "</name><description>" << buf << "</description><styleUrl>#slew</styleUrl>"
      << timeSpan(s, sl.t0_s, sl.t1_s) << lineString(sl.sub_satellite) << "</Placemark>\n";
  }
  k << "</Folder>\n</Document>\n</kml>\n";
  return k.str();
}

}  // namespace vizir
