// The mission: plain data mirroring the scenario file of doc/formats.md §2, key for key.
// Units are those of the file and are carried in every name (`altitude_km`, `roll_deg`);
// physics code converts to SI radians/metres where it reads these fields. Keeping the file's
// units here makes load -> save -> load exact (no deg->rad->deg rounding). The parts that geometry
// reads (the geodetic vocabulary, the orbit, the camera) are defined beside that geometry and
// composed here, so that the lower layers of core never include the scenario.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/earth/geodetic_types.hpp"
#include "core/imaging/camera_spec.hpp"
#include "core/orbit/orbit_spec.hpp"

namespace vizir {

using Vec3d = std::array<double, 3>;
using Mat3d = std::array<std::array<double, 3>, 3>;

struct WheelsSpec {
  std::vector<Vec3d> axes_body;  ///< unit spin axes in body axes
  double max_torque_N_m = 1e-3;
  double max_momentum_N_m_s = 0.05;
};

struct DragSpec {
  double area_m2 = 0.1;
  double cd = 2.2;
  Vec3d cp_offset_m{0.0, 0.0, 0.0};  ///< centre of pressure from the centre of mass, body axes
};

struct SpacecraftSpec {
  Mat3d inertia_kg_m2{{{0.7, 0.002, 0.005}, {0.002, 0.579, 0.009}, {0.005, 0.009, 0.5}}};
  double max_torque_N_m = 1e-3;
  double min_torque_N_m = 0.0;
  std::optional<double> max_rate_deg_s;
  double max_off_nadir_deg = 60.0;  ///< field of regard: the largest boresight angle from nadir
  std::optional<WheelsSpec> wheels;
  std::optional<DragSpec> drag;
  Vec3d residual_dipole_A_m2{0.0, 0.0, 0.0};
};

/// Gains used when a scenario gives neither k_a_N_m/k_w_N_m_s nor bandwidth_hz/damping.
constexpr double kDefaultControllerBandwidth_hz = 0.1;
constexpr double kDefaultControllerDamping = 0.9;

/// PD/Lyapunov controller (000 eq 7). Gains: both k_a_N_m and k_w_N_m_s, or both bandwidth_hz
/// and damping (derived gains), or none of the four (the defaults above).
struct ControllerSpec {
  std::string kind = "pd_lyapunov";
  std::optional<double> k_a_N_m;
  std::optional<double> k_w_N_m_s;
  std::optional<double> bandwidth_hz;
  std::optional<double> damping;
  double period_s = 0.1;
};

struct DisturbancesSpec {
  bool gravity_gradient = true;
  bool aerodynamic = true;
  bool magnetic = false;
  Mat3d inertia_error_kg_m2{};  ///< what the controller does not know; zero by default
};

struct SimulationSpec {
  double step_s = 0.01;
  Vec3d initial_attitude_error_deg{0.0, 0.0, 0.0};
  Vec3d initial_rate_error_deg_s{0.0, 0.0, 0.0};
};

enum class RouteKind { Track, Orthodromic, Curve, Area, Stereo };

/// Guidance laws (doc/formats.md §2.9): track routes take zero_pitch, alignment (default), optimal;
/// path-following routes take route_following (default) or optimal.
enum class LawKind { ZeroPitch, Alignment, Optimal, RouteFollowing };

/// A track route's span when the file gives no duration_s (doc/formats.md §2.9).
constexpr double kDefaultTrackDuration_s = 60.0;

struct RouteSpec {
  RouteKind kind = RouteKind::Track;
  LawKind law = LawKind::Alignment;
  double start_s = 0.0;
  std::optional<double> duration_s;
  std::string name;
  int reference_array = 0;
  // track
  double start_roll_deg = 0.0;
  double start_pitch_deg = 0.0;
  std::optional<double> start_yaw_deg;
  VerticalKind vertical = VerticalKind::Geocentric;
  // orthodromic, curve
  std::vector<LatLonDeg> points_deg;
  double height_m = 0.0;
  // area
  std::vector<LatLonDeg> polygon_deg;
  double strip_overlap = 0.1;
  // stereo
  LatLonDeg target_deg;
  double convergence_deg = 20.0;
};

/// A place to image: a point or an area, from the optional "targets" section or a
/// GeoJSON file (core/mission/targets_geojson.hpp).
enum class TargetKind { Point, Area };

struct TargetSpec {
  std::string name;
  int priority = 0;  ///< larger first (the planner's order: priority, then the earliest window)
  TargetKind kind = TargetKind::Point;
  LatLonDeg point_deg;                 ///< a point target
  std::vector<LatLonDeg> polygon_deg;  ///< an area target: its outer ring, not closed
};

/// The optional "imaging" section: when a target may be imaged and how long a point
/// target's route is.
struct ImagingSpec {
  double min_sun_elevation_deg = 10.0;  ///< the Sun at least this high over the target's horizon
  double strip_length_km = 20.0;        ///< a point target's route, centred on it
};

/// The 3D view's camera kinds (ui/render's views): Earth-centred orbit, chase behind the
/// satellite, through the sensor, free.
enum class ViewKind { Orbit, Chase, Sensor, Free };

constexpr double kDefaultChaseDistance_m = 2.5e6;  ///< a chase view's default distance_m

/// The optional "view" section (doc/formats.md §2.10): the 3D view's camera, saved
/// with the mission. Defaults are ui/render/view_settings.hpp's ViewSettings (a chase view's
/// distance kDefaultChaseDistance_m). The free_* vectors are keys of a free view only.
struct ViewSpec {
  ViewKind kind = ViewKind::Orbit;
  double distance_m = 2.2e7;  ///< orbit: eye from the Earth's centre; chase: from the satellite
  double azimuth_deg = 0.0;
  double elevation_deg = 20.0;
  double fov_deg = 40.0;  ///< vertical field of the orbit, chase and free views
  double sensor_fov_deg = 3.0;
  double satellite_scale_m = 3e5;  ///< size the satellite model is drawn at
  Vec3d free_eye_eci_m{3e7, 0.0, 0.0};
  Vec3d free_centre_eci_m{0.0, 0.0, 0.0};
  Vec3d free_up_eci{0.0, 0.0, 1.0};
};

inline bool operator==(const ViewSpec& a, const ViewSpec& b) {
  return a.kind == b.kind && a.distance_m == b.distance_m && a.azimuth_deg == b.azimuth_deg &&
         a.elevation_deg == b.elevation_deg && a.fov_deg == b.fov_deg &&
         a.sensor_fov_deg == b.sensor_fov_deg && a.satellite_scale_m == b.satellite_scale_m &&
         a.free_eye_eci_m == b.free_eye_eci_m && a.free_centre_eci_m == b.free_centre_eci_m &&
         a.free_up_eci == b.free_up_eci;
}
inline bool operator!=(const ViewSpec& a, const ViewSpec& b) { return !(a == b); }

/// The defaults of a view of kind `k`.
inline ViewSpec defaultViewSpec(ViewKind k) {
  ViewSpec v;
  v.kind = k;
  if (k == ViewKind::Chase) v.distance_m = kDefaultChaseDistance_m;
  return v;
}

struct Mission {
  std::string format = "vizir-scenario/1";
  std::string epoch_utc = "2026-03-20T10:00:00Z";
  EllipsoidKind ellipsoid = EllipsoidKind::Wgs84;
  OrbitSpec orbit;
  CameraSpec camera;
  SpacecraftSpec spacecraft;
  ControllerSpec controller;
  DisturbancesSpec disturbances;
  SimulationSpec simulation;
  std::vector<RouteSpec> routes;
  std::optional<ViewSpec> view;  ///< absent: the file has no "view" section
  std::optional<ImagingSpec> imaging;  ///< absent: the file has no "imaging" section (defaults)
  std::vector<TargetSpec> targets;     ///< the optional "targets" section
};

}  // namespace vizir
