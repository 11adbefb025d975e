// Mission -> canonical scenario text: keys in the order of doc/formats.md §2, every field relevant
// to the orbit and route kinds written (fields of other kinds are not keys of the file), optional
// fields and the optional "view" section only when set, names only when non-empty. nlohmann
// prints each double with the shortest digits that read back to the same value, so parse ->
// write is a fixed point.
#include "core/io/atomic_file.hpp"
#include "core/mission/json_reader.hpp"
#include "core/mission/mission_detail.hpp"
#include "core/mission/mission_json.hpp"
#include "core/mission/mission_names.hpp"

namespace vizir {
namespace {

using mission_detail::Json;

Json vec(const Vec3d& v) { return Json::array({v[0], v[1], v[2]}); }
Json mat(const Mat3d& m) { return Json::array({vec(m[0]), vec(m[1]), vec(m[2])}); }
Json points(const std::vector<LatLonDeg>& pts) {
  Json a = Json::array();
  for (const auto& p : pts) a.push_back(Json::array({p.lat_deg, p.lon_deg}));
  return a;
}

Json orbitJson(const OrbitSpec& o) {
  Json j;
  j["kind"] = toString(o.kind);
  switch (o.kind) {
    case OrbitKind::Circular:
      j["altitude_km"] = o.altitude_km;
      j["inclination_deg"] = o.inclination_deg;
      j["raan_deg"] = o.raan_deg;
      j["arg_latitude_deg"] = o.arg_latitude_deg;
      break;
    case OrbitKind::Keplerian:
      j["a_km"] = o.a_km;
      j["e"] = o.e;
      j["inclination_deg"] = o.inclination_deg;
      j["raan_deg"] = o.raan_deg;
      j["arg_perigee_deg"] = o.arg_perigee_deg;
      j["true_anomaly_deg"] = o.true_anomaly_deg;
      break;
    case OrbitKind::SunSynchronous:
      j["altitude_km"] = o.altitude_km;
      j["ltan_h"] = o.ltan_h;
      j["arg_latitude_deg"] = o.arg_latitude_deg;
      break;
    case OrbitKind::Tle:
      j["tle_line1"] = o.tle_line1;
      j["tle_line2"] = o.tle_line2;
      return j;  // SGP4's own perturbations
    case OrbitKind::Ephemeris:
      j["file"] = o.ephemeris_file;
      return j;
  }
  j["perturbations"] = o.j2 ? Json::array({"j2"}) : Json::array();
  return j;
}

Json cameraJson(const CameraSpec& c) {
  Json j;
  j["focal_length_m"] = c.focal_length_m;
  j["image_speed_mm_s"] = c.image_speed_mm_s;
  j["pixel_um"] = c.pixel_um;
  j["tdi_stages"] = c.tdi_stages;
  j["arrays"] = Json::array();
  for (const auto& a : c.arrays) {
    Json ja;
    if (!a.name.empty()) ja["name"] = a.name;
    ja["x_mm"] = a.x_mm;
    ja["z_mm"] = a.z_mm;
    ja["half_length_mm"] = a.half_length_mm;
    ja["zones"] = a.zones;
    j["arrays"].push_back(ja);
  }
  const auto& q = c.mount_quat_cam_from_body;
  j["mount_quat_cam_from_body"] = Json::array({q[0], q[1], q[2], q[3]});
  return j;
}

Json spacecraftJson(const SpacecraftSpec& s) {
  Json j;
  j["inertia_kg_m2"] = mat(s.inertia_kg_m2);
  j["max_torque_N_m"] = s.max_torque_N_m;
  j["min_torque_N_m"] = s.min_torque_N_m;
  if (s.max_rate_deg_s) j["max_rate_deg_s"] = *s.max_rate_deg_s;
  j["max_off_nadir_deg"] = s.max_off_nadir_deg;
  if (s.wheels) {
    Json w;
    w["axes"] = Json::array();
    for (const auto& a : s.wheels->axes_body) w["axes"].push_back(vec(a));
    w["max_torque_N_m"] = s.wheels->max_torque_N_m;
    w["max_momentum_N_m_s"] = s.wheels->max_momentum_N_m_s;
    j["wheels"] = w;
  }
  if (s.drag) {
    Json d;
    d["area_m2"] = s.drag->area_m2;
    d["cd"] = s.drag->cd;
    d["cp_offset_m"] = vec(s.drag->cp_offset_m);
    j["drag"] = d;
  }
  j["residual_dipole_A_m2"] = vec(s.residual_dipole_A_m2);
  return j;
}

Json controllerJson(const ControllerSpec& c) {
  Json j;
  j["kind"] = c.kind;
  if (c.k_a_N_m) j["k_a_N_m"] = *c.k_a_N_m;
  if (c.k_w_N_m_s) j["k_w_N_m_s"] = *c.k_w_N_m_s;
  if (c.bandwidth_hz) j["bandwidth_hz"] = *c.bandwidth_hz;
  if (c.damping) j["damping"] = *c.damping;
  j["period_s"] = c.period_s;
  return j;
}

Json routeJson(const RouteSpec& r) {
  Json j;
  j["kind"] = toString(r.kind);
  if (!r.name.empty()) j["name"] = r.name;
  j["law"] = toString(r.law);
  j["start_s"] = r.start_s;
  if (r.duration_s) j["duration_s"] = *r.duration_s;
  j["reference_array"] = r.reference_array;
  switch (r.kind) {
    case RouteKind::Track:
      j["start_roll_deg"] = r.start_roll_deg;
      j["start_pitch_deg"] = r.start_pitch_deg;
      if (r.start_yaw_deg) j["start_yaw_deg"] = *r.start_yaw_deg;
      j["vertical"] = r.vertical == VerticalKind::Geodetic ? "geodetic" : "geocentric";
      break;
    case RouteKind::Orthodromic:
    case RouteKind::Curve:
      j["points_deg"] = points(r.points_deg);
      j["height_m"] = r.height_m;
      break;
    case RouteKind::Area:
      j["polygon_deg"] = points(r.polygon_deg);
      j["strip_overlap"] = r.strip_overlap;
      break;
    case RouteKind::Stereo:
      j["target_deg"] = Json::array({r.target_deg.lat_deg, r.target_deg.lon_deg});
      j["convergence_deg"] = r.convergence_deg;
      break;
  }
  return j;
}

Json viewJson(const ViewSpec& v) {
  Json j;
  j["kind"] = toString(v.kind);
  j["distance_m"] = v.distance_m;
  j["azimuth_deg"] = v.azimuth_deg;
  j["elevation_deg"] = v.elevation_deg;
  j["fov_deg"] = v.fov_deg;
  j["sensor_fov_deg"] = v.sensor_fov_deg;
  j["satellite_scale_m"] = v.satellite_scale_m;
  if (v.kind == ViewKind::Free) {
    j["free_eye_eci_m"] = vec(v.free_eye_eci_m);
    j["free_centre_eci_m"] = vec(v.free_centre_eci_m);
    j["free_up_eci"] = vec(v.free_up_eci);
  }
  return j;
}

Json targetJson(const TargetSpec& t) {
  Json j;
  j["name"] = t.name;
  j["priority"] = t.priority;
  if (t.kind == TargetKind::Point)
    j["point_deg"] = Json::array({t.point_deg.lat_deg, t.point_deg.lon_deg});
  else
    j["polygon_deg"] = points(t.polygon_deg);
  return j;
}

}  // namespace

std::string missionToJson(const Mission& m) {
  Json j;
  j["format"] = m.format;
  j["epoch_utc"] = m.epoch_utc;
  j["ellipsoid"] = toString(m.ellipsoid);
  j["orbit"] = orbitJson(m.orbit);
  j["camera"] = cameraJson(m.camera);
  j["spacecraft"] = spacecraftJson(m.spacecraft);
  j["controller"] = controllerJson(m.controller);
  Json d;
  d["gravity_gradient"] = m.disturbances.gravity_gradient;
  d["aerodynamic"] = m.disturbances.aerodynamic;
  d["magnetic"] = m.disturbances.magnetic;
  d["inertia_error_kg_m2"] = mat(m.disturbances.inertia_error_kg_m2);
  j["disturbances"] = d;
  Json s;
  s["step_s"] = m.simulation.step_s;
  s["initial_attitude_error_deg"] = vec(m.simulation.initial_attitude_error_deg);
  s["initial_rate_error_deg_s"] = vec(m.simulation.initial_rate_error_deg_s);
  j["simulation"] = s;
  j["routes"] = Json::array();
  for (const auto& r : m.routes) j["routes"].push_back(routeJson(r));
  if (m.view) j["view"] = viewJson(*m.view);  // only a file that has the section gets it back
  if (m.imaging) {
    j["imaging"]["min_sun_elevation_deg"] = m.imaging->min_sun_elevation_deg;
    j["imaging"]["strip_length_km"] = m.imaging->strip_length_km;
  }
  if (!m.targets.empty()) {
    j["targets"] = Json::array();
    for (const TargetSpec& t : m.targets) j["targets"].push_back(targetJson(t));
  }
  // Invalid UTF-8 in an in-memory name is replaced rather than thrown on.
  return j.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

std::string missionTextAt(const Mission& m, const std::string& path) {
  if (m.orbit.kind != OrbitKind::Ephemeris) return missionToJson(m);
  Mission there = m;  // a relative ephemeris file keeps naming the same file from the new folder
  there.orbit = mission_detail::rebasedOrbit(m.orbit, mission_detail::folderOf(path));
  return missionToJson(there);
}

void saveMission(const Mission& m, const std::string& path) { writeFileAtomic(path, missionTextAt(m, path)); }

}  // namespace vizir
