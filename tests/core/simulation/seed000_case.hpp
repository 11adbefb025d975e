// Seed 000 §4 as a scenario built in C++: TabletSat-Aurora (J, 1e-3 / 1e-7 N m, ideal torquer),
// V = 50 mm/s, f = 6 m, circular polar orbit of radius 7000 km over the Krasovsky ellipsoid
// (two-body, as the seed), gravity-gradient and aerodynamic torques, default controller, route
// eq 13 on the window p in [1.2e-3, 2.0e-3] (765 to 1275 km from the North Pole, around the
// curvature peak of l = 1000 at l p = pi/2). The seed gives neither the window nor the pass:
// the orbit's node and phase are chosen so that the spacecraft passes over the middle of the
// window's ground path in the middle of the imaging (t0 = 1000 s), near nadir throughout.
#pragma once

#include <cmath>
#include <memory>

#include "core/earth/constants.hpp"
#include "core/guidance/guidance_plan.hpp"
#include "core/guidance/route_following_law.hpp"
#include "core/route/seed000_curve.hpp"

namespace vizir::test {

inline Mission seed000Mission() {
  Mission m;
  m.ellipsoid = EllipsoidKind::Krasovsky;
  m.orbit.kind = OrbitKind::Circular;
  m.orbit.altitude_km = 7000.0 - 6378.245;
  m.orbit.inclination_deg = 90.0;
  m.orbit.j2 = false;
  m.camera.focal_length_m = 6.0;
  m.camera.image_speed_mm_s = 50.0;
  m.spacecraft.inertia_kg_m2 = {{{0.7, 0.002, 0.005}, {0.002, 0.579, 0.009}, {0.005, 0.009, 0.5}}};
  m.spacecraft.max_torque_N_m = 1e-3;
  m.spacecraft.min_torque_N_m = 1e-7;
  m.disturbances.gravity_gradient = true;
  m.disturbances.aerodynamic = true;
  m.disturbances.magnetic = false;
  return m;
}

struct Seed000Case {
  Mission mission;
  std::shared_ptr<const GuidancePlan> plan;
  const RouteGuidance& route() const { return plan->routes().front(); }
};

inline Seed000Case seed000Case(double l, double node_shift_deg = 0.0, double p0 = 1.2e-3, double p1 = 2.0e-3,
                               double t0_s = 1000.0) {
  Seed000Case c;
  c.mission = seed000Mission();
  Seed000CurveParams params;
  params.l = l;
  params.p0 = p0;
  params.p1 = p1;
  const Ellipsoid krasovsky = Ellipsoid::krasovsky();
  const Seed000Curve probe(krasovsky, params);
  // Place the pass: over the path's midpoint at the middle of the imaging time, estimated from
  // the boresight's ground speed V rho / f with rho ~ the altitude.
  const double duration = probe.length_m() * 6.0 / (0.05 * 621.755e3);
  const double t_mid = t0_s + 0.5 * duration;
  {
    GuidanceEnvironment earth_only(c.mission, t_mid - 1.0, t_mid + 1.0);
    const Eigen::Vector3d mid_eci =
        earth_only.earthRotation().R_ecef_from_eci(t_mid).transpose() * probe.point_ecef_m(0.5 * probe.length_m());
    const double ra = std::atan2(mid_eci.y(), mid_eci.x());
    const double dec = std::asin(mid_eci.z() / mid_eci.norm());
    const double u = kPi - dec;  // descending, just after the North Pole
    const double n = std::sqrt(kEarthMu_m3_s2 / std::pow(7000e3, 3));
    c.mission.orbit.raan_deg = std::fmod((ra + kPi) * kRadToDeg + node_shift_deg + 720.0, 360.0);
    c.mission.orbit.arg_latitude_deg = std::fmod((u - n * t_mid) * kRadToDeg + 3600.0, 360.0);
  }
  auto env = std::make_unique<GuidanceEnvironment>(c.mission, t0_s - 200.0, t0_s + duration * 2 + 200.0);
  RouteGuidance rg;
  rg.route_index = 0;
  rg.name = "seed 000 eq 13, l = " + std::to_string(static_cast<int>(l));
  rg.t0_s = t0_s;
  auto curve = std::make_shared<Seed000Curve>(env->ellipsoid(), params);
  auto law = std::make_shared<RouteFollowingLaw>(*env, *curve, t0_s, 1e9, 60.0 * kDegToRad);
  rg.t1_s = law->endTime_s();
  rg.curve = curve;
  rg.law = law;
  rg.track = sampleLaw(*law, rg.t0_s, rg.t1_s, 0.5);
  c.plan = GuidancePlan::fromRoutes(std::move(env), {rg});
  return c;
}

}  // namespace vizir::test
