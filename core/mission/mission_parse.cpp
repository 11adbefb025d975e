// Scenario text -> Mission: syntax, structure, types, unknown and missing keys, enum names.
// The value rules (ranges, pairings, cross-field checks) live in mission_validate.cpp.
//
// Required keys: `format`, `epoch_utc`, `orbit` and, in it, `kind` and the keys of that kind
// that have no default in doc/formats.md; in each route `kind`, `start_s` and the geometry of its
// kind (track: start_roll_deg, start_pitch_deg; orthodromic/curve: points_deg; area:
// polygon_deg; stereo: target_deg); in `wheels`, `axes`. Everything else takes the defaults of
// core/mission/mission.hpp, which are those of doc/formats.md §2. The optional `view` section (the
// 3D view's camera, a Vizir extension) defaults to an orbit view; free_* keys are a free view's.
#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "core/io/run_files.hpp"
#include "core/mission/mission_detail.hpp"
#include "core/mission/mission_limits.hpp"
#include "core/mission/mission_json.hpp"
#include "core/mission/mission_names.hpp"

namespace vizir {
namespace mission_detail {
namespace {

using KeyList = std::vector<const char*>;

bool contains(const KeyList& keys, const std::string& k) {
  return std::any_of(keys.begin(), keys.end(), [&](const char* x) { return k == x; });
}

/// 1-based line and column of the 0-based byte offset `pos` in `text`.
std::string lineColumn(const std::string& text, size_t pos) {
  pos = std::min(pos, text.size());
  size_t line = 1, line_start = 0;
  for (size_t i = 0; i < pos; ++i)
    if (text[i] == '\n') {
      ++line;
      line_start = i + 1;
    }
  return "line " + std::to_string(line) + ", column " + std::to_string(pos - line_start + 1);
}

/// nlohmann's explanation without its "[json.exception...] parse error at line L, column C: "
/// prefix (we print our own position).
std::string stripNlohmannPrefix(const std::string& what) {
  const size_t bracket = what.find("] ");
  std::string s = bracket == std::string::npos ? what : what.substr(bracket + 2);
  const size_t colon = s.find(": ");
  if (s.rfind("parse error", 0) == 0 && colon != std::string::npos) s = s.substr(colon + 2);
  return s;
}

// ---- orbit ------------------------------------------------------------------------------------

const KeyList kCircularKeys{"altitude_km", "inclination_deg", "raan_deg", "arg_latitude_deg"};
const KeyList kKeplerianKeys{"a_km",     "e",         "inclination_deg", "raan_deg",
                             "arg_perigee_deg", "true_anomaly_deg"};
const KeyList kSunSyncKeys{"altitude_km", "ltan_h", "arg_latitude_deg"};
const KeyList kTleKeys{"tle_line1", "tle_line2"};
const KeyList kEphemerisKeys{"file"};
const KeyList kPerturbationsKey{"perturbations"};  // of the analytic kinds only
const std::vector<const KeyList*> kAllOrbitKeys{&kCircularKeys, &kKeplerianKeys, &kSunSyncKeys,
                                                &kTleKeys, &kEphemerisKeys, &kPerturbationsKey};

const KeyList& orbitKeys(OrbitKind k) {
  static const KeyList none;
  switch (k) {
    case OrbitKind::Circular: return kCircularKeys;
    case OrbitKind::Keplerian: return kKeplerianKeys;
    case OrbitKind::SunSynchronous: return kSunSyncKeys;
    case OrbitKind::Tle:
    case OrbitKind::Ephemeris: return none;  // string keys, read by parseOrbit
  }
  return kCircularKeys;
}

bool analytic(OrbitKind k) { return k != OrbitKind::Tle && k != OrbitKind::Ephemeris; }

void parsePerturbations(const Json& v, const std::string& path, Diagnostics& d, bool& j2) {
  if (!v.is_array()) {
    d.add(path, "expected an array of strings (\"j2\"), got " + describeType(v), DiagnosticCode::WrongType);
    return;
  }
  bool have_j2 = false, ok = true;
  for (size_t i = 0; i < v.size(); ++i) {
    std::string s;
    const std::string p = childPath(path, i);
    if (!readString(v[i], p, d, s)) {
      ok = false;
    } else if (s != "j2") {
      d.add(p, "unknown perturbation \"" + s + "\" (expected \"j2\")", DiagnosticCode::UnknownName);
      ok = false;
    } else if (have_j2) {
      d.add(p, "perturbation \"j2\" is listed twice", DiagnosticCode::DuplicateKey);
      ok = false;
    }
    have_j2 = have_j2 || s == "j2";
  }
  if (ok) j2 = have_j2;
}

void parseOrbit(const Json* v, OrbitSpec& o, Diagnostics& d) {
  ObjectReader r(v, "/orbit", d);
  if (!r.present()) return;
  std::optional<OrbitKind> kind;
  if (const Json* k = r.require("kind")) {
    std::string s;
    if (readString(*k, r.pathOf("kind"), d, s)) {
      kind = orbitKindFromString(s);
      if (!kind)
        d.add(r.pathOf("kind"), "unknown orbit kind \"" + s +
                                    "\" (expected circular, keplerian, sun_synchronous, tle or ephemeris)",
            DiagnosticCode::UnknownName);
    }
  }
  if (!kind) {  // unknown kind: accept the keys of every kind, read none of them
    for (const KeyList* keys : kAllOrbitKeys)
      for (const char* key : *keys) r.get(key);
    r.finish();
    return;
  }
  o.kind = *kind;
  if (analytic(*kind)) {
    if (const Json* p = r.get("perturbations")) parsePerturbations(*p, r.pathOf("perturbations"), d, o.j2);
  } else {
    o.j2 = false;  // SGP4 and a file carry their own perturbations
  }
  if (*kind == OrbitKind::Tle) {
    if (const Json* x = r.require("tle_line1")) readString(*x, r.pathOf("tle_line1"), d, o.tle_line1);
    if (const Json* x = r.require("tle_line2")) readString(*x, r.pathOf("tle_line2"), d, o.tle_line2);
  }
  if (*kind == OrbitKind::Ephemeris)
    if (const Json* x = r.require("file")) readString(*x, r.pathOf("file"), d, o.ephemeris_file);
  const std::map<std::string, double*> fields{
      {"altitude_km", &o.altitude_km},         {"inclination_deg", &o.inclination_deg},
      {"raan_deg", &o.raan_deg},               {"arg_latitude_deg", &o.arg_latitude_deg},
      {"a_km", &o.a_km},                       {"e", &o.e},
      {"arg_perigee_deg", &o.arg_perigee_deg}, {"true_anomaly_deg", &o.true_anomaly_deg},
      {"ltan_h", &o.ltan_h}};
  for (const char* key : orbitKeys(*kind)) {
    const bool optional = std::strcmp(key, "arg_latitude_deg") == 0;
    const Json* x = optional ? r.get(key) : r.require(key);
    if (x) readNumber(*x, r.pathOf(key), d, *fields.at(key));
  }
  const std::string kind_name = toString(*kind);
  r.finish([&](const std::string& key) {
    for (const KeyList* keys : kAllOrbitKeys)
      if (contains(*keys, key)) return "not a key of " + withArticle(kind_name) + " orbit";
    return std::string();
  });
}

// ---- camera, spacecraft, controller, disturbances, simulation ---------------------------------

void parseCamera(const Json* v, CameraSpec& c, Diagnostics& d) {
  ObjectReader r(v, "/camera", d);
  r.number("focal_length_m", c.focal_length_m);
  r.number("image_speed_mm_s", c.image_speed_mm_s);
  r.number("pixel_um", c.pixel_um);
  r.integer("tdi_stages", c.tdi_stages);
  if (const Json* m = r.get("mount_quat_cam_from_body"))
    readNumbers<4>(*m, r.pathOf("mount_quat_cam_from_body"), d, c.mount_quat_cam_from_body);
  if (const Json* a = r.get("arrays")) {
    const std::string path = r.pathOf("arrays");
    if (!a->is_array()) {
      d.add(path, "expected an array of detector arrays, got " + describeType(*a), DiagnosticCode::WrongType);
    } else {
      c.arrays.clear();
      for (size_t i = 0; i < a->size(); ++i) {
        DetectorArraySpec s;
        ObjectReader ar(&(*a)[i], childPath(path, i), d);
        ar.number("x_mm", s.x_mm);
        ar.number("z_mm", s.z_mm);
        ar.number("half_length_mm", s.half_length_mm);
        ar.integer("zones", s.zones);
        ar.string("name", s.name);
        ar.finish();
        c.arrays.push_back(s);
      }
    }
  }
  r.finish();
}

void parseSpacecraft(const Json* v, SpacecraftSpec& s, Diagnostics& d) {
  ObjectReader r(v, "/spacecraft", d);
  r.matrix3("inertia_kg_m2", s.inertia_kg_m2);
  r.number("max_torque_N_m", s.max_torque_N_m);
  r.number("min_torque_N_m", s.min_torque_N_m);
  r.number("max_rate_deg_s", s.max_rate_deg_s);
  r.number("max_off_nadir_deg", s.max_off_nadir_deg);
  r.vec3("residual_dipole_A_m2", s.residual_dipole_A_m2);
  if (const Json* w = r.get("wheels")) {
    ObjectReader wr(w, r.pathOf("wheels"), d);
    if (wr.present()) {
      WheelsSpec ws;
      if (const Json* axes = wr.require("axes")) {
        const std::string path = wr.pathOf("axes");
        if (!axes->is_array()) {
          d.add(path, "expected an array of [x, y, z] axes, got " + describeType(*axes), DiagnosticCode::WrongType);
        } else {
          for (size_t i = 0; i < axes->size(); ++i) {
            Vec3d a{0.0, 0.0, 0.0};
            readNumbers<3>((*axes)[i], childPath(path, i), d, a);
            ws.axes_body.push_back(a);
          }
        }
      }
      wr.number("max_torque_N_m", ws.max_torque_N_m);
      wr.number("max_momentum_N_m_s", ws.max_momentum_N_m_s);
      wr.finish();
      s.wheels = ws;
    }
  }
  if (const Json* g = r.get("drag")) {
    ObjectReader dr(g, r.pathOf("drag"), d);
    if (dr.present()) {
      DragSpec ds;
      dr.number("area_m2", ds.area_m2);
      dr.number("cd", ds.cd);
      dr.vec3("cp_offset_m", ds.cp_offset_m);
      dr.finish();
      s.drag = ds;
    }
  }
  r.finish();
}

void parseController(const Json* v, ControllerSpec& c, Diagnostics& d) {
  ObjectReader r(v, "/controller", d);
  r.string("kind", c.kind);
  r.number("k_a_N_m", c.k_a_N_m);
  r.number("k_w_N_m_s", c.k_w_N_m_s);
  r.number("bandwidth_hz", c.bandwidth_hz);
  r.number("damping", c.damping);
  r.number("period_s", c.period_s);
  r.finish();
}

void parseDisturbances(const Json* v, DisturbancesSpec& s, Diagnostics& d) {
  ObjectReader r(v, "/disturbances", d);
  r.boolean("gravity_gradient", s.gravity_gradient);
  r.boolean("aerodynamic", s.aerodynamic);
  r.boolean("magnetic", s.magnetic);
  r.matrix3("inertia_error_kg_m2", s.inertia_error_kg_m2);
  r.finish();
}

void parseSimulation(const Json* v, SimulationSpec& s, Diagnostics& d) {
  ObjectReader r(v, "/simulation", d);
  r.number("step_s", s.step_s);
  r.vec3("initial_attitude_error_deg", s.initial_attitude_error_deg);
  r.vec3("initial_rate_error_deg_s", s.initial_rate_error_deg_s);
  r.finish();
}

// ---- routes -----------------------------------------------------------------------------------

const KeyList kTrackKeys{"start_roll_deg", "start_pitch_deg", "start_yaw_deg", "vertical"};
const KeyList kPathKeys{"points_deg", "height_m"};  // orthodromic and curve
const KeyList kAreaKeys{"polygon_deg", "strip_overlap"};
const KeyList kStereoKeys{"target_deg", "convergence_deg"};

bool readLatLon(const Json& v, const std::string& path, Diagnostics& d, LatLonDeg& out) {
  std::array<double, 2> ll{};
  if (!v.is_array() || v.size() != 2) {
    d.add(path, "expected a [latitude, longitude] pair, got " +
                    (v.is_array() ? "an array of " + std::to_string(v.size()) + " elements"
                                  : describeType(v)), DiagnosticCode::WrongType);
    return false;
  }
  if (!readNumbers<2>(v, path, d, ll)) return false;
  out = {ll[0], ll[1]};
  return true;
}

void readPoints(const Json& v, const std::string& path, Diagnostics& d,
                std::vector<LatLonDeg>& out) {
  if (!v.is_array()) {
    d.add(path, "expected an array of [latitude, longitude] pairs, got " + describeType(v), DiagnosticCode::WrongType);
    return;
  }
  out.clear();
  for (size_t i = 0; i < v.size(); ++i) {
    LatLonDeg p;
    if (readLatLon(v[i], childPath(path, i), d, p)) out.push_back(p);
  }
  // A point that failed to read is dropped and has its own message; later indices would shift,
  // so the value rules are not applied to this list.
  if (out.size() != v.size()) d.quiet(path);
}

void parseRoute(const Json& v, const std::string& path, RouteSpec& rt, Diagnostics& d) {
  ObjectReader r(&v, path, d);
  if (!r.present()) return;
  std::optional<RouteKind> kind;
  if (const Json* k = r.require("kind")) {
    std::string s;
    if (readString(*k, r.pathOf("kind"), d, s)) {
      kind = routeKindFromString(s);
      if (!kind)
        d.add(r.pathOf("kind"), "unknown route kind \"" + s +
                                    "\" (expected track, orthodromic, curve, area or stereo)", DiagnosticCode::UnknownName);
    }
  }
  if (kind) {
    rt.kind = *kind;
    rt.law = defaultLaw(*kind);
  }
  if (const Json* l = r.get("law")) {
    std::string s;
    if (readString(*l, r.pathOf("law"), d, s)) {
      const auto law = lawFromString(s);
      if (law) {
        rt.law = *law;
      } else {
        std::string expected = kind ? " for " + withArticle(toString(*kind)) + " route (expected " +
                                          allowedLawsText(*kind) + ")"
                                    : " (expected zero_pitch, alignment, optimal or "
                                      "route_following)";
        d.add(r.pathOf("law"), "unknown law \"" + s + "\"" + expected, DiagnosticCode::UnknownName);
      }
    }
  }
  if (const Json* s = r.require("start_s")) readNumber(*s, r.pathOf("start_s"), d, rt.start_s);
  r.number("duration_s", rt.duration_s);
  r.string("name", rt.name);
  r.integer("reference_array", rt.reference_array);
  if (!kind) {
    for (const KeyList* keys : {&kTrackKeys, &kPathKeys, &kAreaKeys, &kStereoKeys})
      for (const char* key : *keys) r.get(key);
    r.finish();
    return;
  }
  switch (*kind) {
    case RouteKind::Track:
      if (const Json* x = r.require("start_roll_deg"))
        readNumber(*x, r.pathOf("start_roll_deg"), d, rt.start_roll_deg);
      if (const Json* x = r.require("start_pitch_deg"))
        readNumber(*x, r.pathOf("start_pitch_deg"), d, rt.start_pitch_deg);
      r.number("start_yaw_deg", rt.start_yaw_deg);
      if (const Json* x = r.get("vertical")) {
        std::string s;
        if (readString(*x, r.pathOf("vertical"), d, s)) {
          if (s == "geocentric" || s == "geodetic")
            rt.vertical = s == "geodetic" ? VerticalKind::Geodetic : VerticalKind::Geocentric;
          else
            d.add(r.pathOf("vertical"),
                  "unknown vertical \"" + s + "\" (expected geocentric or geodetic)", DiagnosticCode::UnknownName);
        }
      }
      break;
    case RouteKind::Orthodromic:
    case RouteKind::Curve:
      if (const Json* x = r.require("points_deg"))
        readPoints(*x, r.pathOf("points_deg"), d, rt.points_deg);
      r.number("height_m", rt.height_m);
      break;
    case RouteKind::Area:
      if (const Json* x = r.require("polygon_deg"))
        readPoints(*x, r.pathOf("polygon_deg"), d, rt.polygon_deg);
      r.number("strip_overlap", rt.strip_overlap);
      break;
    case RouteKind::Stereo:
      if (const Json* x = r.require("target_deg"))
        readLatLon(*x, r.pathOf("target_deg"), d, rt.target_deg);
      r.number("convergence_deg", rt.convergence_deg);
      break;
  }
  const std::string kind_name = toString(*kind);
  r.finish([&](const std::string& key) {
    for (const KeyList* keys : {&kTrackKeys, &kPathKeys, &kAreaKeys, &kStereoKeys})
      if (contains(*keys, key)) return "not a key of " + withArticle(kind_name) + " route";
    return std::string();
  });
}

void parseRoutes(const Json* v, std::vector<RouteSpec>& routes, Diagnostics& d) {
  if (!v) return;
  if (!v->is_array()) {
    d.add("/routes", "expected an array of routes, got " + describeType(*v), DiagnosticCode::WrongType);
    return;
  }
  routes.assign(v->size(), RouteSpec{});
  for (size_t i = 0; i < v->size(); ++i)
    parseRoute((*v)[i], childPath("/routes", i), routes[i], d);
}

// ---- view -------------------------------------------------------------------------------------

const KeyList kFreeViewKeys{"free_eye_eci_m", "free_centre_eci_m", "free_up_eci"};

void parseView(const Json* v, std::optional<ViewSpec>& out, Diagnostics& d) {
  ObjectReader r(v, "/view", d);
  if (!r.present()) return;
  ViewKind kind = ViewKind::Orbit;
  bool kind_known = true;
  if (const Json* k = r.get("kind")) {
    std::string s;
    kind_known = false;
    if (readString(*k, r.pathOf("kind"), d, s)) {
      if (const auto parsed = viewKindFromString(s)) {
        kind = *parsed;
        kind_known = true;
      } else {
        const std::string guess = closestKey(s, {"orbit", "chase", "sensor", "free"});
        d.add(r.pathOf("kind"), "unknown view kind \"" + s + "\" (" +
                                    (guess.empty() ? "" : "did you mean " + guess + "? ") +
                                    "expected orbit, chase, sensor or free)", DiagnosticCode::UnknownName);
      }
    }
  }
  ViewSpec spec = defaultViewSpec(kind);
  r.number("distance_m", spec.distance_m);
  r.number("azimuth_deg", spec.azimuth_deg);
  r.number("elevation_deg", spec.elevation_deg);
  r.number("fov_deg", spec.fov_deg);
  r.number("sensor_fov_deg", spec.sensor_fov_deg);
  r.number("satellite_scale_m", spec.satellite_scale_m);
  if (!kind_known) {  // unknown kind: the free keys are known, not read
    for (const char* key : kFreeViewKeys) r.get(key);
    r.finish();
    out = spec;
    return;
  }
  if (kind == ViewKind::Free) {
    r.vec3("free_eye_eci_m", spec.free_eye_eci_m);
    r.vec3("free_centre_eci_m", spec.free_centre_eci_m);
    r.vec3("free_up_eci", spec.free_up_eci);
  }
  out = spec;
  const std::string kind_name = toString(kind);
  r.finish([&](const std::string& key) {
    if (contains(kFreeViewKeys, key)) return "not a key of " + withArticle(kind_name) + " view";
    return std::string();
  });
}

// ---- imaging and targets ------------------------------------------------------------

void parseImaging(const Json* v, std::optional<ImagingSpec>& out, Diagnostics& d) {
  ObjectReader r(v, "/imaging", d);
  if (!r.present()) return;
  ImagingSpec spec;
  r.number("min_sun_elevation_deg", spec.min_sun_elevation_deg);
  r.number("strip_length_km", spec.strip_length_km);
  r.finish();
  out = spec;
}

/// A target: "name", optional "priority", and exactly one of "point_deg" (a point) or
/// "polygon_deg" (an area).
void parseTarget(const Json& v, const std::string& path, TargetSpec& t, Diagnostics& d) {
  ObjectReader r(&v, path, d);
  if (!r.present()) return;
  if (const Json* n = r.require("name")) readString(*n, r.pathOf("name"), d, t.name);
  r.integer("priority", t.priority);
  const Json* point = r.get("point_deg");
  const Json* polygon = r.get("polygon_deg");
  if (point && polygon)
    d.add(r.pathOf("polygon_deg"), "a target is a point (point_deg) or an area (polygon_deg), not both");
  else if (!point && !polygon)
    d.add(path, "a target needs point_deg (a point) or polygon_deg (an area)");
  if (point && !polygon) {
    t.kind = TargetKind::Point;
    readLatLon(*point, r.pathOf("point_deg"), d, t.point_deg);
  } else if (polygon && !point) {
    t.kind = TargetKind::Area;
    readPoints(*polygon, r.pathOf("polygon_deg"), d, t.polygon_deg);
  }
  r.finish();
}

void parseTargets(const Json* v, std::vector<TargetSpec>& targets, Diagnostics& d) {
  if (!v) return;
  if (!v->is_array()) {
    d.add("/targets", "expected an array of targets, got " + describeType(*v));
    return;
  }
  targets.assign(v->size(), TargetSpec{});
  for (size_t i = 0; i < v->size(); ++i) parseTarget((*v)[i], childPath("/targets", i), targets[i], d);
}

/// The byte offset where arrays and objects first nest deeper than kMaxJsonDepth (outside
/// strings), or npos. Checked before parsing: a value nested 100,000 deep must not reach the
/// parser's or the document's recursion.
size_t tooDeepAt(const std::string& text) {
  int depth = 0;
  bool in_string = false, escaped = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char ch = text[i];
    if (in_string) {
      if (escaped) escaped = false;
      else if (ch == '\\') escaped = true;
      else if (ch == '"') in_string = false;
    } else if (ch == '"') {
      in_string = true;
    } else if (ch == '[' || ch == '{') {
      if (++depth > kMaxJsonDepth) return i;
    } else if (ch == ']' || ch == '}') {
      --depth;
    }
  }
  return std::string::npos;
}

/// Parses `text`, recording every key that appears twice in one object (nlohmann keeps the
/// last silently, which would hide a typo-level mistake) with its path.
Json parseRejectingDuplicates(const std::string& text, Diagnostics& d) {
  struct Frame {
    bool object = false;
    std::string key;   // object: the key being read
    size_t count = 0;  // array: elements started so far
    std::set<std::string> keys;
  };
  std::vector<Frame> stack;
  auto elementStarts = [&] {
    if (!stack.empty() && !stack.back().object) ++stack.back().count;
  };
  auto containerPath = [&] {
    std::string path;
    for (size_t i = 0; i + 1 < stack.size(); ++i)
      path = stack[i].object ? childPath(path, stack[i].key) : childPath(path, stack[i].count - 1);
    return path;
  };
  const Json::parser_callback_t cb = [&](int, Json::parse_event_t ev, Json& parsed) {
    switch (ev) {
      case Json::parse_event_t::object_start:
      case Json::parse_event_t::array_start:
        elementStarts();
        stack.push_back(Frame{ev == Json::parse_event_t::object_start, {}, 0, {}});
        break;
      case Json::parse_event_t::object_end:
      case Json::parse_event_t::array_end:
        if (!stack.empty()) stack.pop_back();
        break;
      case Json::parse_event_t::key:
        if (!stack.empty() && stack.back().object && parsed.is_string()) {
          Frame& f = stack.back();
          f.key = parsed.get<std::string>();
          if (!f.keys.insert(f.key).second)
            d.add(childPath(containerPath(), f.key), "duplicate key (only one value may be given)", DiagnosticCode::DuplicateKey);
        }
        break;
      case Json::parse_event_t::value:
        elementStarts();
        break;
    }
    return true;
  };
  return Json::parse(text, cb);
}

}  // namespace

bool parseJsonDocument(const std::string& text, Json& doc, Diagnostics& d) {
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) {
    d.addFile("the file is empty", DiagnosticCode::File);
    return false;
  }
  if (const size_t deep = tooDeepAt(text); deep != std::string::npos) {
    d.addFile(lineColumn(text, deep) + ": arrays and objects nested more than " +
              std::to_string(kMaxJsonDepth) + " deep (README, Limits)");
    return false;
  }
  try {
    doc = parseRejectingDuplicates(text, d);
  } catch (const Json::parse_error& e) {
    // e.byte: 1-based index of the character at which the parser stopped.
    const size_t pos = e.byte == 0 ? 0 : e.byte - 1;
    d.addFile(lineColumn(text, pos) + ": JSON syntax error: " + stripNlohmannPrefix(e.what()));
    return false;
  } catch (const Json::out_of_range& e) {
    // Number overflow ("1e999" would be infinity): nlohmann names the token but not its place.
    std::string what = stripNlohmannPrefix(e.what()), where;
    const size_t q1 = what.find('\''), q2 = what.rfind('\'');
    if (q1 != std::string::npos && q2 > q1 + 1) {
      const size_t at = text.find(what.substr(q1 + 1, q2 - q1 - 1));
      if (at != std::string::npos) where = lineColumn(text, at) + ": ";
    }
    d.addFile(where + "number out of range (not a finite double): " + what);
    return false;
  } catch (const Json::exception& e) {
    d.addFile(std::string("JSON error: ") + stripNlohmannPrefix(e.what()));
    return false;
  }
  return true;
}

void parseInto(const std::string& text, Mission& m, Diagnostics& d, bool& have_document) {
  have_document = false;
  Json doc;
  if (!parseJsonDocument(text, doc, d)) return;
  ObjectReader root(&doc, "", d);
  if (!root.present()) return;
  have_document = true;
  if (const Json* f = root.require("format")) readString(*f, "/format", d, m.format);
  if (const Json* e = root.require("epoch_utc")) readString(*e, "/epoch_utc", d, m.epoch_utc);
  if (const Json* e = root.get("ellipsoid")) {
    std::string s;
    if (readString(*e, "/ellipsoid", d, s)) {
      if (auto k = ellipsoidFromString(s))
        m.ellipsoid = *k;
      else
        d.add("/ellipsoid", "unknown ellipsoid \"" + s + "\" (expected wgs84 or krasovsky)", DiagnosticCode::UnknownName);
    }
  }
  parseOrbit(root.require("orbit"), m.orbit, d);
  parseCamera(root.get("camera"), m.camera, d);
  parseSpacecraft(root.get("spacecraft"), m.spacecraft, d);
  parseController(root.get("controller"), m.controller, d);
  parseDisturbances(root.get("disturbances"), m.disturbances, d);
  parseSimulation(root.get("simulation"), m.simulation, d);
  parseRoutes(root.get("routes"), m.routes, d);
  parseView(root.get("view"), m.view, d);
  parseImaging(root.get("imaging"), m.imaging, d);
  parseTargets(root.get("targets"), m.targets, d);
  root.finish();
}

}  // namespace mission_detail

namespace {
std::string joinLines(const std::vector<std::string>& lines) {
  std::string s;
  for (size_t i = 0; i < lines.size(); ++i) s += (i ? "\n" : "") + lines[i];
  return s;
}

/// A validation message is dropped when the parser already reported its path (the value there
/// is a default, not the user's), a path inside it, or, after a bad `kind`, the whole object.
bool suppressed(const std::string& path, const std::vector<std::string>& prefixes) {
  for (const auto& p : prefixes)
    if (path == p || path.rfind(p + "/", 0) == 0) return true;
  return false;
}

std::vector<std::string> messagesOf(const std::vector<Diagnostic>& diagnostics) {
  std::vector<std::string> out;
  for (const Diagnostic& d : diagnostics) out.push_back(d.message());
  return out;
}

std::vector<Diagnostic> wholeFile(const std::vector<std::string>& messages) {
  std::vector<Diagnostic> out;
  for (const std::string& m : messages) {
    Diagnostic d;
    d.code = DiagnosticCode::File;
    d.whole_file = true;
    d.text = m;
    out.push_back(d);
  }
  return out;
}

}  // namespace

ScenarioError::ScenarioError(std::vector<Diagnostic> diagnostics)
    : InputError(joinLines(messagesOf(diagnostics))),
      diagnostics_(std::move(diagnostics)),
      messages_(messagesOf(diagnostics_)) {}

ScenarioError::ScenarioError(const std::vector<std::string>& messages)
    : ScenarioError(wholeFile(messages)) {}

Mission parseMission(const std::string& text, const std::string& file_label,
                     const std::string& base_dir) {
  using namespace mission_detail;
  Mission m;
  Diagnostics parse_diag;
  bool have_document = false;
  parseInto(text, m, parse_diag, have_document);
  m.orbit.base_dir = base_dir;
  std::vector<Diagnostic> problems;
  std::vector<std::string> prefixes;
  for (const auto& e : parse_diag.entries) {
    problems.push_back(toDiagnostic(file_label, e));
    prefixes.push_back(e.path);
  }
  for (const auto& p : parse_diag.quiet_paths) prefixes.push_back(p);
  for (const auto& e : parse_diag.entries) {
    const std::string tail = "/kind";
    if (e.path.size() >= tail.size() &&
        e.path.compare(e.path.size() - tail.size(), tail.size(), tail) == 0)
      prefixes.push_back(e.path.substr(0, e.path.size() - tail.size()));
  }
  if (have_document) {
    Diagnostics value_diag;
    validateInto(m, value_diag);
    for (const auto& e : value_diag.entries)
      if (!suppressed(e.path, prefixes)) problems.push_back(toDiagnostic(file_label, e));
  }
  if (!problems.empty()) throw ScenarioError(std::move(problems));
  return m;
}

std::string mission_detail::readInputText(const std::string& path) {
  try {
    checkInputFile(path);  // a directory is said to be one, not "the file is empty"
  } catch (const InputError& e) {
    throw ScenarioError({e.what()});
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError({path + ": cannot read the file: " + std::strerror(errno)});
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw ScenarioError({path + ": error while reading the file"});
  return ss.str();
}

Mission loadMission(const std::string& path) {
  return parseMission(mission_detail::readInputText(path), path, mission_detail::folderOf(path));
}

Mission loadMissionWithRoutes(const std::string& path) {
  Mission m = loadMission(path);
  if (m.routes.empty()) throw ScenarioError({path + ": /routes: the mission has no route to guide"});
  return m;
}

std::vector<Diagnostic> validateMissionDiagnostics(const Mission& m, const std::string& file_label) {
  mission_detail::Diagnostics d;
  mission_detail::validateInto(m, d);
  std::vector<Diagnostic> out;
  for (const auto& e : d.entries) out.push_back(mission_detail::toDiagnostic(file_label, e));
  return out;
}

std::vector<std::string> validateMission(const Mission& m, const std::string& file_label) {
  return messagesOf(validateMissionDiagnostics(m, file_label));
}

}  // namespace vizir
