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
#include "core/mission/view_spec.hpp"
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
  std::optional<ViewSpec> view;  ///< absent: the file has no "view" section (missionView)
  std::optional<ImagingSpec> imaging;  ///< absent: the file has no "imaging" section (defaults)
  std::vector<TargetSpec> targets;     ///< the optional "targets" section
};

/// The view a mission asks for: its "view" section, or the defaults of an orbit view.
inline ViewSpec missionView(const Mission& m) { return m.view.value_or(defaultViewSpec(ViewKind::Orbit)); }

}  // namespace vizir
