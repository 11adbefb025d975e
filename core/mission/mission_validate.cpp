// Value rules of a scenario (doc/formats.md §2). The parser (mission_parse.cpp)
// has already checked syntax, types, unknown keys ("unknown key (did you mean ...?)", keys of
// another kind: "not a key of a circular orbit"), required keys and enum names; these rules
// apply to a Mission, read from a file or edited in memory. Every message carries the JSON path
// of the offending key. Rules:
//
// top      format == "vizir-scenario/1"; epoch_utc parses as ISO 8601 UTC (parseUtcIso8601)
//          and ERFA accepts the date.
// orbit    every number finite. circular: altitude_km in [150, 40000], inclination_deg in
//          [0, 180]. sun_synchronous: altitude_km in [150, 40000] and low enough for a
//          sun-synchronous inclination to exist (sunSynchronousCosInclination, the initial
//          state's own condition on the mission's ellipsoid: |cos i| <= 1), ltan_h in [0, 24).
//          keplerian: e in [0, 1), perigee altitude a_km (1 - e) - 6378.137 >= 150 km,
//          inclination_deg in [0, 180]. tle: both lines read (core/orbit/tle.hpp: 69 columns,
//          checksums, every field; the message names the line's pointer and the column) and SGP4
//          starts from them. ephemeris: `file` given and readable (relative to the scenario's
//          folder); its content is read by the commands.
// camera   focal_length_m, image_speed_mm_s, pixel_um > 0; tdi_stages >= 1; arrays non-empty,
//          each half_length_mm > 0, zones >= 1, x_mm, z_mm finite; mount_quat_cam_from_body
//          |q| within 1e-6 of 1.
// craft    inertia_kg_m2 finite, symmetric (|I_ij - I_ji| <= 1e-9 max|I|), positive definite
//          (Cholesky), principal moments obey the triangle inequality (each <= sum of the other
//          two, relative tolerance 1e-9); max_torque_N_m > 0; 0 <= min_torque_N_m <
//          max_torque_N_m; max_rate_deg_s > 0 if given. wheels: at least 3 axes, each of norm
//          > 0 (stored as given, not normalised), together spanning 3D (smallest singular value
//          of the unit axes > 1e-6); max_torque_N_m, max_momentum_N_m_s > 0. drag: area_m2 >= 0,
//          cd > 0, cp_offset_m finite. residual_dipole_A_m2 finite.
// control  kind == "pd_lyapunov"; gains given as k_a_N_m and k_w_N_m_s, or as bandwidth_hz and
//          damping, never a mixture nor half a pair; neither pair means the defaults
//          kDefaultControllerBandwidth_hz / kDefaultControllerDamping; every gain > 0;
//          period_s > 0.
// disturb  inertia_error_kg_m2 finite and symmetric, inertia + error positive definite.
// sim      step_s > 0 and <= controller.period_s; initial errors finite.
// limits   (core/mission/mission_limits.hpp) focal_length_m <= kMaxFocalLength_m,
//          image_speed_mm_s >= kMinImageSpeed_mm_s; zones <= kMaxArrayZones; step_s and period_s >=
//          kMinSimulationStep_s; start_s <= kMaxRouteStart_s; duration_s in [kMinRouteDuration_s,
//          kMaxRouteDuration_s]; the closed loop over the routes' span within kMaxSimulationSteps
//          steps and kMaxSimulationRows control periods.
// routes   law pairs with the kind (track: zero_pitch | alignment | optimal; orthodromic,
//          curve, area, stereo: route_following | optimal); start_s >= 0; duration_s > 0 if
//          given; reference_array indexes camera.arrays. track: start_roll_deg and
//          start_pitch_deg in [-90, 90], start_yaw_deg in [-180, 180]. orthodromic >= 2
//          points_deg, curve >= 3, area >= 3 polygon_deg; each point latitude in [-90, 90],
//          longitude in [-180, 360); no point equal to the previous one (longitudes compared
//          modulo 360, any longitude at a pole); height_m in [-1000, 20000]. area: strip_overlap
//          in [0, 1). stereo: target_deg a valid point, convergence_deg in (0, 90).
//          Routes may be listed in any order (doc/formats.md §2.9); where both spans are
//          known (duration_s, or a track's default 60 s), two routes must not overlap in time:
//          the message is at the later one's start_s and names both pointers.
// view     (optional) distance_m > 0, and for an orbit view (eye at distance_m from the Earth's
//          centre) > 6378137 m; azimuth_deg finite; elevation_deg in [-90, 90], a chase view's
//          in (-90, 90) (at +-90 it would look along its up, the radius); fov_deg and
//          sensor_fov_deg in (0, 170); satellite_scale_m > 0. free: the three vectors finite,
//          eye != centre, free_up_eci not zero nor parallel to centre - eye (sine of the angle
//          > 1e-6).
// imaging  (optional) min_sun_elevation_deg in [-90, 90]; strip_length_km in (0, 1000].
// targets  (optional) name non-empty and unique; priority in [0, 1000]; a point a valid point;
//          an area >= 3 polygon_deg points, each valid, none equal to the previous one nor the
//          last to the first (the ring is closed by the reader).
// Not checked here (needs the orbit geometry): an orthodromic/curve duration_s longer than the
// route's length allows; that is the route builder's error.
#include <algorithm>
#include <cmath>
#include <optional>

#include <Eigen/Dense>

#include "core/io/run_files.hpp"
#include "core/mission/mission_detail.hpp"
#include "core/mission/mission_limits.hpp"
#include "core/mission/mission_names.hpp"
#include "core/mission/sampling_rule.hpp"
#include "core/orbit/initial_state.hpp"
#include "core/orbit/sgp4.hpp"
#include "core/orbit/tle.hpp"
#include "core/time/utc_time.hpp"

namespace vizir::mission_detail {
namespace {

constexpr double kEarthRadiusForAltitude_km = 6378.137;  // WGS-84 a, as doc/formats.md §2.3 says
constexpr double kMinAltitude_km = 150.0;
constexpr double kMaxAltitude_km = 40000.0;

class Checker {
 public:
  explicit Checker(Diagnostics& d) : d_(d) {}

  bool finite(const std::string& path, double x) {
    if (std::isfinite(x)) return true;
    d_.add(path, "number is not finite", DiagnosticCode::NotFinite);
    return false;
  }
  void finite3(const std::string& path, const Vec3d& v) {
    for (size_t i = 0; i < 3; ++i) finite(childPath(path, i), v[i]);
  }
  void positive(const std::string& path, double x) {
    if (finite(path, x) && !(x > 0.0))
      d_.add(path, "must be > 0, got " + numberText(x), DiagnosticCode::NotPositive);
  }
  /// `what` x is outside [lo, hi] (or [lo, hi) with hi_open, (lo, hi) with both open).
  void range(const std::string& path, double x, double lo, double hi, const std::string& what,
             bool lo_open = false, bool hi_open = false) {
    if (!finite(path, x)) return;
    const bool ok = (lo_open ? x > lo : x >= lo) && (hi_open ? x < hi : x <= hi);
    if (!ok)
      d_.add(path, what + " " + numberText(x) + " is outside " + (lo_open ? "(" : "[") +
                       numberText(lo) + ", " + numberText(hi) + (hi_open ? ")" : "]"),
             DiagnosticCode::OutOfRange);
  }
  void add(const std::string& path, const std::string& message,
           DiagnosticCode code = DiagnosticCode::Rule) {
    d_.add(path, message, code);
  }

 private:
  Diagnostics& d_;
};

Eigen::Matrix3d toEigen(const Mat3d& m) {
  Eigen::Matrix3d e;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) e(i, j) = m[i][j];
  return e;
}

/// Finite and symmetric; returns false (with a message) otherwise.
bool checkSymmetric(Checker& c, const std::string& path, const Mat3d& m) {
  bool ok = true;
  for (size_t i = 0; i < 3; ++i)
    for (size_t j = 0; j < 3; ++j) ok = c.finite(childPath(childPath(path, i), j), m[i][j]) && ok;
  if (!ok) return false;
  const double scale = toEigen(m).cwiseAbs().maxCoeff();
  for (size_t i = 0; i < 3; ++i)
    for (size_t j = i + 1; j < 3; ++j)
      if (std::fabs(m[i][j] - m[j][i]) > 1e-9 * scale) {
        c.add(path, "matrix is not symmetric: [" + std::to_string(i) + "][" + std::to_string(j) +
                        "] = " + numberText(m[i][j]) + " but [" + std::to_string(j) + "][" +
                        std::to_string(i) + "] = " + numberText(m[j][i]));
        ok = false;
      }
  return ok;
}

bool positiveDefinite(const Eigen::Matrix3d& m) {
  const Eigen::LLT<Eigen::Matrix3d> llt(0.5 * (m + m.transpose()));
  return llt.info() == Eigen::Success &&
         Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(m, Eigen::EigenvaluesOnly)
                 .eigenvalues()
                 .minCoeff() > 0.0;
}

void checkInertia(Checker& c, const std::string& path, const Mat3d& inertia) {
  if (!checkSymmetric(c, path, inertia)) return;
  const Eigen::Matrix3d e = toEigen(inertia);
  if (!positiveDefinite(e)) {
    c.add(path, "inertia is not positive definite");
    return;
  }
  const Eigen::Vector3d p =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(e, Eigen::EigenvaluesOnly).eigenvalues();
  // Ascending: only the largest can exceed the sum of the other two.
  if (p(2) > (p(0) + p(1)) * (1.0 + 1e-9))
    c.add(path, "principal moments " + numberText(p(0)) + ", " + numberText(p(1)) + ", " +
                    numberText(p(2)) + " violate the triangle inequality (no rigid body has them)");
}

void checkOrbit(Checker& c, const OrbitSpec& o, EllipsoidKind ellipsoid) {
  const std::string p = "/orbit";
  auto altitude = [&] {
    c.range(p + "/altitude_km", o.altitude_km, kMinAltitude_km, kMaxAltitude_km, "altitude");
  };
  switch (o.kind) {
    case OrbitKind::Circular:
      altitude();
      c.range(p + "/inclination_deg", o.inclination_deg, 0.0, 180.0, "inclination");
      c.finite(p + "/raan_deg", o.raan_deg);
      c.finite(p + "/arg_latitude_deg", o.arg_latitude_deg);
      break;
    case OrbitKind::SunSynchronous: {
      altitude();
      c.range(p + "/ltan_h", o.ltan_h, 0.0, 24.0, "local time of the ascending node", false, true);
      c.finite(p + "/arg_latitude_deg", o.arg_latitude_deg);
      if (std::isfinite(o.altitude_km) && o.altitude_km >= kMinAltitude_km) {
        // The orbit the initial state builds: radius Re of the mission's ellipsoid + altitude.
        const double cos_i =
            sunSynchronousCosInclination(equatorialRadius_m(ellipsoid) + o.altitude_km * 1e3);
        if (cos_i < -1.0)
          c.add(p + "/altitude_km", "no sun-synchronous orbit exists at altitude " +
                                        numberText(o.altitude_km) + " km (J2 is too weak there)");
      }
      break;
    }
    case OrbitKind::Keplerian: {
      c.finite(p + "/a_km", o.a_km);
      c.range(p + "/e", o.e, 0.0, 1.0, "eccentricity", false, true);
      c.range(p + "/inclination_deg", o.inclination_deg, 0.0, 180.0, "inclination");
      c.finite(p + "/raan_deg", o.raan_deg);
      c.finite(p + "/arg_perigee_deg", o.arg_perigee_deg);
      c.finite(p + "/true_anomaly_deg", o.true_anomaly_deg);
      const double perigee_km = o.a_km * (1.0 - o.e) - kEarthRadiusForAltitude_km;
      if (std::isfinite(perigee_km) && o.e >= 0.0 && o.e < 1.0 && perigee_km < kMinAltitude_km)
        c.add(p + "/a_km", "perigee altitude a_km (1 - e) - 6378.137 = " + numberText(perigee_km) +
                               " km is below " + numberText(kMinAltitude_km) + " km");
      break;
    }
    case OrbitKind::Tle:
      try {
        const Tle tle = parseTle(o.tle_line1, o.tle_line2);
        const Sgp4Error e = Sgp4(sgp4Elements(tle)).initError();
        if (e != Sgp4Error::None && e != Sgp4Error::Decayed)
          c.add(p + "/tle_line2", std::string("SGP4 cannot start from these elements: ") + sgp4ErrorText(e));
      } catch (const TleError& e) {
        c.add(p + "/tle_line" + std::to_string(e.line()),
              "column " + std::to_string(e.column()) + ": " + e.problem());
      }
      break;
    case OrbitKind::Ephemeris:
      if (o.ephemeris_file.empty()) {
        c.add(p + "/file", "the ephemeris file is not given");
        break;
      }
      try {
        checkInputFile(ephemerisPath(o));
      } catch (const InputError& e) {
        c.add(p + "/file", std::string("the ephemeris file ") + e.what());
      }
      break;
  }
}

void checkCamera(Checker& c, const CameraSpec& cam) {
  const std::string p = "/camera";
  c.positive(p + "/focal_length_m", cam.focal_length_m);
  if (std::isfinite(cam.focal_length_m) && cam.focal_length_m > kMaxFocalLength_m)
    c.add(p + "/focal_length_m", "focal length " + numberText(cam.focal_length_m) + " m is beyond the limit of " +
                                     numberText(kMaxFocalLength_m) + " m (README, Limits)");
  c.positive(p + "/image_speed_mm_s", cam.image_speed_mm_s);
  if (std::isfinite(cam.image_speed_mm_s) && cam.image_speed_mm_s > 0.0 && cam.image_speed_mm_s < kMinImageSpeed_mm_s)
    c.add(p + "/image_speed_mm_s", "image speed " + numberText(cam.image_speed_mm_s) + " mm/s is below the limit of " +
                                       numberText(kMinImageSpeed_mm_s) + " mm/s (README, Limits)");
  c.positive(p + "/pixel_um", cam.pixel_um);
  if (cam.tdi_stages < 1)
    c.add(p + "/tdi_stages", "must be >= 1, got " + std::to_string(cam.tdi_stages));
  if (cam.arrays.empty()) c.add(p + "/arrays", "at least one detector array is needed");
  for (size_t i = 0; i < cam.arrays.size(); ++i) {
    const std::string a = childPath(p + "/arrays", i);
    const DetectorArraySpec& s = cam.arrays[i];
    c.finite(a + "/x_mm", s.x_mm);
    c.finite(a + "/z_mm", s.z_mm);
    c.positive(a + "/half_length_mm", s.half_length_mm);
    if (s.zones < 1) c.add(a + "/zones", "must be >= 1, got " + std::to_string(s.zones));
    if (s.zones > kMaxArrayZones)
      c.add(a + "/zones", std::to_string(s.zones) + " zones is beyond the limit of " +
                              std::to_string(kMaxArrayZones) + " (README, Limits)");
  }
  const auto& q = cam.mount_quat_cam_from_body;
  const std::string qp = p + "/mount_quat_cam_from_body";
  bool finite = true;
  for (size_t i = 0; i < 4; ++i) finite = c.finite(childPath(qp, i), q[i]) && finite;
  const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (finite && !(std::fabs(norm - 1.0) <= 1e-6))
    c.add(qp, "quaternion norm " + numberText(norm) + " is not 1 (tolerance 1e-6)");
}

void checkSpacecraft(Checker& c, const SpacecraftSpec& s) {
  const std::string p = "/spacecraft";
  checkInertia(c, p + "/inertia_kg_m2", s.inertia_kg_m2);
  c.positive(p + "/max_torque_N_m", s.max_torque_N_m);
  if (c.finite(p + "/min_torque_N_m", s.min_torque_N_m)) {
    if (s.min_torque_N_m < 0.0)
      c.add(p + "/min_torque_N_m", "must be >= 0, got " + numberText(s.min_torque_N_m));
    else if (std::isfinite(s.max_torque_N_m) && !(s.min_torque_N_m < s.max_torque_N_m))
      c.add(p + "/min_torque_N_m", "min_torque_N_m " + numberText(s.min_torque_N_m) +
                                       " must be below max_torque_N_m " +
                                       numberText(s.max_torque_N_m));
  }
  if (s.max_rate_deg_s) c.positive(p + "/max_rate_deg_s", *s.max_rate_deg_s);
  c.range(p + "/max_off_nadir_deg", s.max_off_nadir_deg, 0.0, 85.0, "off-nadir limit", true);
  c.finite3(p + "/residual_dipole_A_m2", s.residual_dipole_A_m2);
  if (s.wheels) {
    const std::string w = p + "/wheels";
    const auto& axes = s.wheels->axes_body;
    if (axes.size() < 3)
      c.add(w + "/axes", "at least 3 wheel axes are needed, got " + std::to_string(axes.size()));
    Eigen::MatrixXd unit(3, static_cast<Eigen::Index>(axes.size()));
    bool axes_ok = true;
    for (size_t i = 0; i < axes.size(); ++i) {
      const std::string ap = childPath(w + "/axes", i);
      bool finite = true;
      for (size_t k = 0; k < 3; ++k) finite = c.finite(childPath(ap, k), axes[i][k]) && finite;
      const Eigen::Vector3d a(axes[i][0], axes[i][1], axes[i][2]);
      if (finite && !(a.norm() > 0.0)) c.add(ap, "wheel axis is zero");
      axes_ok = axes_ok && finite && a.norm() > 0.0;
      if (axes_ok) unit.col(static_cast<Eigen::Index>(i)) = a.normalized();
    }
    if (axes_ok && axes.size() >= 3 &&
        Eigen::JacobiSVD<Eigen::MatrixXd>(unit).singularValues().minCoeff() <= 1e-6)
      c.add(w + "/axes", "wheel axes do not span 3D (all in one plane or line)");
    c.positive(w + "/max_torque_N_m", s.wheels->max_torque_N_m);
    c.positive(w + "/max_momentum_N_m_s", s.wheels->max_momentum_N_m_s);
  }
  if (s.drag) {
    const std::string dp = p + "/drag";
    if (c.finite(dp + "/area_m2", s.drag->area_m2) && s.drag->area_m2 < 0.0)
      c.add(dp + "/area_m2", "must be >= 0, got " + numberText(s.drag->area_m2));
    c.positive(dp + "/cd", s.drag->cd);
    c.finite3(dp + "/cp_offset_m", s.drag->cp_offset_m);
  }
}

void checkController(Checker& c, const ControllerSpec& k) {
  const std::string p = "/controller";
  if (const auto problem = controllerKindProblem(k.kind)) c.add(p + "/kind", *problem, DiagnosticCode::UnknownName);
  for (const auto& [key, v] : {std::pair{"k_a_N_m", k.k_a_N_m}, std::pair{"k_w_N_m_s", k.k_w_N_m_s},
                               std::pair{"bandwidth_hz", k.bandwidth_hz},
                               std::pair{"damping", k.damping}})
    if (v) c.positive(p + "/" + key, *v);
  const bool gains = k.k_a_N_m || k.k_w_N_m_s, derived = k.bandwidth_hz || k.damping;
  if (gains && derived) {
    c.add(p, "give either k_a_N_m and k_w_N_m_s or bandwidth_hz and damping, not a mixture");
  } else if (gains && !(k.k_a_N_m && k.k_w_N_m_s)) {
    c.add(p + (k.k_a_N_m ? "/k_w_N_m_s" : "/k_a_N_m"),
          "k_a_N_m and k_w_N_m_s go together: this one is missing");
  } else if (derived && !(k.bandwidth_hz && k.damping)) {
    c.add(p + (k.bandwidth_hz ? "/damping" : "/bandwidth_hz"),
          "bandwidth_hz and damping go together: this one is missing");
  }
  c.positive(p + "/period_s", k.period_s);
  if (std::isfinite(k.period_s) && k.period_s > 0.0 && k.period_s < kMinSimulationStep_s)
    c.add(p + "/period_s", "control period " + numberText(k.period_s) + " s is below the limit of " +
                               numberText(kMinSimulationStep_s) + " s (README, Limits)");
}

void checkDisturbances(Checker& c, const DisturbancesSpec& d, const Mat3d& inertia) {
  const std::string p = "/disturbances/inertia_error_kg_m2";
  if (!checkSymmetric(c, p, d.inertia_error_kg_m2)) return;
  const Eigen::Matrix3d sum = toEigen(inertia) + toEigen(d.inertia_error_kg_m2);
  // Only when the nominal inertia is itself valid (its own message says otherwise).
  if (sum.allFinite() && positiveDefinite(toEigen(inertia)) && !positiveDefinite(sum))
    c.add(p, "inertia_kg_m2 + inertia_error_kg_m2 is not positive definite");
}

void checkSimulation(Checker& c, const SimulationSpec& s, double period_s) {
  const std::string p = "/simulation";
  c.positive(p + "/step_s", s.step_s);
  if (std::isfinite(s.step_s) && s.step_s > 0.0 && s.step_s < kMinSimulationStep_s)
    c.add(p + "/step_s", "step " + numberText(s.step_s) + " s is below the limit of " +
                             numberText(kMinSimulationStep_s) + " s (README, Limits)");
  // The grid's own rule; its "> 0" problems are the checks' above and checkController's.
  if (const auto problem = samplingProblem(s.step_s, period_s);
      problem && problem->code == DiagnosticCode::Rule)
    c.add(problem->pointer, problem->text, problem->code);
  c.finite3(p + "/initial_attitude_error_deg", s.initial_attitude_error_deg);
  c.finite3(p + "/initial_rate_error_deg_s", s.initial_rate_error_deg_s);
}

/// "a track route", "an orthodromic route".
std::string aRoute(RouteKind k) {
  return withArticle(toString(k)) + " route";
}

std::string routeLabel(const std::vector<RouteSpec>& routes, size_t i) {
  return childPath("/routes", i) + (routes[i].name.empty() ? "" : " (\"" + routes[i].name + "\")");
}

/// Messages at the point itself (".../points_deg/0: latitude 91 ..."); true when both are in range.
bool checkPoint(Checker& c, const std::string& path, const LatLonDeg& p) {
  c.range(path, p.lat_deg, -90.0, 90.0, "latitude");
  c.range(path, p.lon_deg, -180.0, 360.0, "longitude", false, true);
  return std::isfinite(p.lat_deg) && std::isfinite(p.lon_deg) && p.lat_deg >= -90.0 &&
         p.lat_deg <= 90.0 && p.lon_deg >= -180.0 && p.lon_deg < 360.0;
}

bool samePoint(const LatLonDeg& a, const LatLonDeg& b) {
  if (a.lat_deg != b.lat_deg) return false;
  if (std::fabs(a.lat_deg) == 90.0) return true;  // every longitude is the pole
  return std::fmod(a.lon_deg - b.lon_deg + 720.0, 360.0) == 0.0;
}

void checkPoints(Checker& c, const std::string& path, const std::vector<LatLonDeg>& pts,
                 size_t min_count, const std::string& what) {
  if (pts.size() < min_count)
    c.add(path, what + " needs at least " + std::to_string(min_count) + " points, got " +
                    std::to_string(pts.size()));
  for (size_t i = 0; i < pts.size(); ++i) {
    const std::string pp = childPath(path, i);
    const bool ok = checkPoint(c, pp, pts[i]);
    if (ok && i > 0 && samePoint(pts[i], pts[i - 1]))
      c.add(pp, "point repeats the previous one (" + numberText(pts[i].lat_deg) + ", " +
                    numberText(pts[i].lon_deg) + ")");
  }
}

void checkRoute(Checker& c, const std::string& p, const RouteSpec& r, size_t n_arrays) {
  if (!lawAllowed(r.kind, r.law))
    c.add(p + "/law", aRoute(r.kind) + " does not take law \"" +
                          toString(r.law) + "\" (expected " + allowedLawsText(r.kind) + ")");
  if (c.finite(p + "/start_s", r.start_s) && r.start_s < 0.0)
    c.add(p + "/start_s", "must be >= 0, got " + numberText(r.start_s));
  else if (r.start_s > kMaxRouteStart_s)
    c.add(p + "/start_s", "start " + numberText(r.start_s) + " s is beyond the limit of " +
                              numberText(kMaxRouteStart_s) + " s (7 days after the epoch; README, Limits)");
  if (r.duration_s && c.finite(p + "/duration_s", *r.duration_s)) {
    if (!(*r.duration_s > 0.0))
      c.add(p + "/duration_s", "must be > 0, got " + numberText(*r.duration_s));
    else if (*r.duration_s < kMinRouteDuration_s || *r.duration_s > kMaxRouteDuration_s)
      c.add(p + "/duration_s", "duration " + numberText(*r.duration_s) + " s is outside the limits [" +
                                   numberText(kMinRouteDuration_s) + ", " + numberText(kMaxRouteDuration_s) +
                                   "] s (README, Limits)");
  }
  if (r.reference_array < 0 || static_cast<size_t>(r.reference_array) >= n_arrays)
    c.add(p + "/reference_array", "array index " + std::to_string(r.reference_array) +
                                      " is not in camera.arrays (" + std::to_string(n_arrays) +
                                      " arrays: 0 to " + std::to_string(int(n_arrays) - 1) + ")");
  switch (r.kind) {
    case RouteKind::Track:
      c.range(p + "/start_roll_deg", r.start_roll_deg, -90.0, 90.0, "roll");
      c.range(p + "/start_pitch_deg", r.start_pitch_deg, -90.0, 90.0, "pitch");
      if (r.start_yaw_deg) c.range(p + "/start_yaw_deg", *r.start_yaw_deg, -180.0, 180.0, "yaw");
      break;
    case RouteKind::Orthodromic:
    case RouteKind::Curve:
      checkPoints(c, p + "/points_deg", r.points_deg, r.kind == RouteKind::Curve ? 3 : 2,
                  aRoute(r.kind));
      c.range(p + "/height_m", r.height_m, -1000.0, 20000.0, "height");
      break;
    case RouteKind::Area:
      checkPoints(c, p + "/polygon_deg", r.polygon_deg, 3, "an area polygon");
      c.range(p + "/strip_overlap", r.strip_overlap, 0.0, 1.0, "strip overlap", false, true);
      break;
    case RouteKind::Stereo:
      checkPoint(c, p + "/target_deg", r.target_deg);
      c.range(p + "/convergence_deg", r.convergence_deg, 0.0, 90.0, "convergence", true, true);
      break;
  }
}

// A route's span when the file fixes it (duration_s, or a track's default), else nullopt: the
// path routes' ends are computed by the guidance, which refuses overlaps itself.
std::optional<double> knownEnd_s(const RouteSpec& r) {
  if (r.duration_s) return r.start_s + *r.duration_s;
  if (r.kind == RouteKind::Track) return r.start_s + kDefaultTrackDuration_s;
  return std::nullopt;
}

void checkRoutes(Checker& c, const std::vector<RouteSpec>& routes, size_t n_arrays) {
  for (size_t i = 0; i < routes.size(); ++i) checkRoute(c, childPath("/routes", i), routes[i], n_arrays);
  for (size_t i = 0; i < routes.size(); ++i) {
    const auto end_i = knownEnd_s(routes[i]);
    if (!end_i || !std::isfinite(routes[i].start_s) || !std::isfinite(*end_i)) continue;
    for (size_t j = 0; j < routes.size(); ++j) {
      if (j == i) continue;
      const auto end_j = knownEnd_s(routes[j]);
      if (!end_j || !std::isfinite(routes[j].start_s) || !std::isfinite(*end_j)) continue;
      // Reported once, at the route that starts later (the later in the file on a tie).
      const bool later = routes[i].start_s > routes[j].start_s ||
                         (routes[i].start_s == routes[j].start_s && i > j);
      if (!later || routes[i].start_s >= *end_j) continue;
      c.add(childPath("/routes", i) + "/start_s",
            routeLabel(routes, i) + " starts at " + numberText(routes[i].start_s) + " s, before " +
                routeLabel(routes, j) + " ends at " + numberText(*end_j) + " s: routes overlap in time");
      break;
    }
  }
}

void checkView(Checker& c, const ViewSpec& v) {
  const std::string p = "/view";
  const double earth_m = kEarthRadiusForAltitude_km * 1e3;
  if (v.kind != ViewKind::Orbit)
    c.positive(p + "/distance_m", v.distance_m);
  else if (c.finite(p + "/distance_m", v.distance_m) && !(v.distance_m > earth_m))
    c.add(p + "/distance_m", "an orbit view's distance from the Earth's centre must exceed the "
                             "Earth's radius " + numberText(earth_m) + " m, got " +
                             numberText(v.distance_m) + " (the eye would be inside the Earth)");
  c.finite(p + "/azimuth_deg", v.azimuth_deg);
  c.range(p + "/elevation_deg", v.elevation_deg, -90.0, 90.0, "elevation");
  if (v.kind == ViewKind::Chase && std::fabs(v.elevation_deg) == 90.0)
    c.add(p + "/elevation_deg", "a chase view at elevation " + numberText(v.elevation_deg) +
                                    " looks along its up (the satellite's radius)");
  c.range(p + "/fov_deg", v.fov_deg, 0.0, 170.0, "field of view", true, true);
  c.range(p + "/sensor_fov_deg", v.sensor_fov_deg, 0.0, 170.0, "field of view", true, true);
  c.positive(p + "/satellite_scale_m", v.satellite_scale_m);
  if (v.kind != ViewKind::Free) return;
  c.finite3(p + "/free_eye_eci_m", v.free_eye_eci_m);
  c.finite3(p + "/free_centre_eci_m", v.free_centre_eci_m);
  c.finite3(p + "/free_up_eci", v.free_up_eci);
  const Eigen::Vector3d eye(v.free_eye_eci_m.data()), centre(v.free_centre_eci_m.data()),
      up(v.free_up_eci.data());
  if (!eye.allFinite() || !centre.allFinite() || !up.allFinite()) return;
  const Eigen::Vector3d look = centre - eye;
  if (!(look.norm() > 0.0)) {
    c.add(p + "/free_centre_eci_m", "the centre is the eye: the free view looks nowhere");
  } else if (!(up.norm() > 0.0)) {
    c.add(p + "/free_up_eci", "up vector is zero");
  } else if (!(look.normalized().cross(up.normalized()).norm() > 1e-6)) {
    c.add(p + "/free_up_eci", "up vector is parallel to the line of sight (free_centre_eci_m - "
                              "free_eye_eci_m): no up on the screen");
  }
}

/// The closed loop runs from the first route's start to the last route's end: a lower bound of
/// that span from the keys (a route without duration_s: a track's 60 s, an area's or a stereo
/// pair's 900 s window, a path's 0), so that check refuses what simulate would (the exact span is
/// checked again by the simulation, core/simulation/route_simulation.cpp).
void checkSimulationWork(Checker& c, const Mission& m) {
  if (m.routes.empty()) return;
  double t0 = 1e300, t1 = -1e300;
  for (const RouteSpec& r : m.routes) {
    if (!std::isfinite(r.start_s) || r.start_s < 0.0 || r.start_s > kMaxRouteStart_s) return;
    double d = 0.0;
    if (r.kind == RouteKind::Track) d = kDefaultTrackDuration_s;
    if (r.kind == RouteKind::Area || r.kind == RouteKind::Stereo) d = 900.0;
    if (r.duration_s) d = *r.duration_s;
    if (!std::isfinite(d) || d < 0.0 || d > kMaxRouteDuration_s) return;
    t0 = std::min(t0, r.start_s);
    t1 = std::max(t1, r.start_s + d);
  }
  const double step = m.simulation.step_s, period = m.controller.period_s;
  if (!(step >= kMinSimulationStep_s) || !(period >= kMinSimulationStep_s) || !std::isfinite(step) ||
      !std::isfinite(period))
    return;  // their own messages
  const double span = t1 - t0;
  const std::string from = " from t = " + numberText(t0) + " to " + numberText(t1) + " s";
  if (span / step > kMaxSimulationSteps)
    c.add("/simulation/step_s", "the closed loop" + from + " at step " + numberText(step) +
                                    " s takes " + numberText(std::ceil(span / step)) +
                                    " steps, beyond the limit of " + numberText(kMaxSimulationSteps) +
                                    " (README, Limits): give a larger step_s");
  else if (span / period > kMaxSimulationRows)
    c.add("/controller/period_s", "the closed loop" + from + " sampled every control period " +
                                      numberText(period) + " s keeps " +
                                      numberText(std::ceil(span / period)) +
                                      " samples, beyond the limit of " + numberText(kMaxSimulationRows) +
                                      " (README, Limits): give a larger period_s");
}

void checkImaging(Checker& c, const ImagingSpec& im) {
  c.range("/imaging/min_sun_elevation_deg", im.min_sun_elevation_deg, -90.0, 90.0, "elevation");
  c.range("/imaging/strip_length_km", im.strip_length_km, 0.0, 1000.0, "length", true);
}

}  // namespace

void validateTargets(const std::vector<TargetSpec>& targets, const TargetPointer& where,
                     Diagnostics& d) {
  Checker c(d);
  for (size_t i = 0; i < targets.size(); ++i) {
    const TargetSpec& t = targets[i];
    if (t.name.empty()) c.add(where(i, "name"), "a target needs a non-empty name");
    for (size_t j = 0; j < i; ++j)
      if (!t.name.empty() && targets[j].name == t.name) {
        c.add(where(i, "name"), "target name \"" + t.name + "\" is also target " + std::to_string(j) +
                                    "'s (names must be unique)");
        break;
      }
    if (t.priority < 0 || t.priority > 1000)
      c.add(where(i, "priority"), "priority " + std::to_string(t.priority) + " is outside [0, 1000]");
    if (t.kind == TargetKind::Point) {
      checkPoint(c, where(i, "point"), t.point_deg);
    } else {
      const std::string p = where(i, "polygon");
      checkPoints(c, p, t.polygon_deg, 3, "an area target");
      if (t.polygon_deg.size() >= 3 && samePoint(t.polygon_deg.front(), t.polygon_deg.back()))
        c.add(childPath(p, t.polygon_deg.size() - 1), "the last point repeats the first (the ring is closed by itself)");
    }
  }
}

void validateInto(const Mission& m, Diagnostics& d) {
  Checker c(d);
  if (m.format != "vizir-scenario/1")
    c.add("/format", "unsupported format \"" + m.format + "\" (expected \"vizir-scenario/1\")");
  const auto cal = parseUtcIso8601(m.epoch_utc);
  if (!cal || !utcToJulianDate(*cal))
    c.add("/epoch_utc", "\"" + m.epoch_utc +
                            "\" is not a valid UTC time (expected YYYY-MM-DDTHH:MM:SS[.fff]Z)");
  checkOrbit(c, m.orbit, m.ellipsoid);
  checkCamera(c, m.camera);
  checkSpacecraft(c, m.spacecraft);
  checkController(c, m.controller);
  checkDisturbances(c, m.disturbances, m.spacecraft.inertia_kg_m2);
  checkSimulation(c, m.simulation, m.controller.period_s);
  checkRoutes(c, m.routes, m.camera.arrays.size());
  checkSimulationWork(c, m);
  if (m.view) checkView(c, *m.view);
  if (m.imaging) checkImaging(c, *m.imaging);
  validateTargets(m.targets, [](size_t i, const char* field) {
    const std::string base = childPath("/targets", i);
    const std::string f = field;
    if (f.empty()) return base;
    return base + "/" + (f == "point" ? "point_deg" : f == "polygon" ? "polygon_deg" : f);
  }, d);
}

}  // namespace vizir::mission_detail
