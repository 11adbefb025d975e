// Guidance core against the seeds' worked examples and an independent reference (Orekit).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/earth/constants.hpp"
#include "core/earth/ellipsoid.hpp"
#include "core/guidance/alignment_law.hpp"
#include "core/guidance/centre_yaw.hpp"
#include "core/guidance/program_angles.hpp"
#include "core/guidance/zero_pitch_law.hpp"
#include "core/imaging/sight.hpp"

namespace vizir {
namespace {

Mission circularMission(double altitude_km, double inclination_deg) {
  Mission m;
  m.epoch_utc = "2008-04-07T00:00:00Z";  // Orekit's test date and node (RAAN 270 deg, EME2000)
  m.orbit.kind = OrbitKind::Circular;
  m.orbit.altitude_km = altitude_km;
  m.orbit.inclination_deg = inclination_deg;
  m.orbit.raan_deg = 270.0;
  m.orbit.arg_latitude_deg = 0.0;
  m.orbit.j2 = false;
  return m;
}

}  // namespace

// 002 §4.2 worked example: circular orbit H = 350 km, i = 90 deg, u = 90 deg (over the pole, so
// a non-rotating Earth there: W_y = W_z = 0), W0 = 7.701 km/s, r = 6721 km, R3 = 6371 km, zero
// pitch, roll beta = 45 deg, psi = 0, central array lambda/f = 0.01215. The seed prints
// D_left = 502.64 km, D_right = 516.55 km (its D1 values correspond to r = 6720 km; doc/models.md
// §4) and Vx_left/f = 0.0145, Vx_right/f = 0.0141 1/s. We use r = 6721 km on the sphere
// R3 = 6371 km and the exact ray intersection and IMV: D_left = 502.55 km, D_right = 516.42 km
// by the seed's own formula with r = 6721 km; ours differ from the seed's printed values by less
// than 0.2 km.
TEST(Seed002WorkedExample, RangesAndLongitudinalImvAtTheArrayEdges) {
  const Ellipsoid sphere(6371e3, 0.0);
  const double r = 6721e3, w0 = 7701.0, f = 6.0, lambda = 0.01215 * f;
  // Frame: orbital axes (X forward, Y up, Z = X x Y) used as the "Earth" frame; the Earth does
  // not rotate in this example.
  CameraPose pose;
  pose.r_ecef_m = Eigen::Vector3d(0, r, 0);
  pose.v_ecef_m_s = Eigen::Vector3d(w0, 0, 0);
  pose.R_cam_from_ecef = R_orbital_from_cam({0.0, 45.0 * kDegToRad, 0.0}).transpose();
  // The zero-pitch program turns with the orbital frame: w = -(W0 / r) Z_o (eq 4.3, psi = 0).
  pose.w_cam_ecef_rad_s = pose.R_cam_from_ecef * Eigen::Vector3d(0, 0, -w0 / r);
  const auto left = sightAt(sphere, pose, {0.0, -lambda}, f, 0.0);
  const auto right = sightAt(sphere, pose, {0.0, lambda}, f, 0.0);
  ASSERT_TRUE(left && right);
  EXPECT_NEAR(left->range_m / 1e3, 502.64, 0.2);
  EXPECT_NEAR(right->range_m / 1e3, 516.55, 0.2);
  // The seed's own local-sphere formula (eq 2.6) with r = 6721 km: D = D1 - sqrt(D1^2 + R^2 - r^2).
  auto seed_range = [&](double z_over_f) {
    const double d1 = (std::cos(M_PI / 4) - std::sin(M_PI / 4) * z_over_f) * r;
    return d1 - std::sqrt(d1 * d1 + 6371e3 * 6371e3 - r * r);
  };
  // The exact depth differs from eq 2.6 only by the cos(delta) = 1 approximation (~1e-4 rel).
  EXPECT_NEAR(left->p_cam_m.z(), seed_range(-0.01215), 0.1e3);
  EXPECT_NEAR(right->p_cam_m.z(), seed_range(0.01215), 0.1e3);
  const ImageVelocity vl = imvLinear(pose, *left, f).at(pose.w_cam_ecef_rad_s);
  const ImageVelocity vr = imvLinear(pose, *right, f).at(pose.w_cam_ecef_rad_s);
  // The seed rounds to 1e-4 and drops the (z/f) w_P = 9.84e-6 1/s term.
  EXPECT_NEAR(vl.vx_m_s / f, 0.0145, 5e-5 + 1e-5);
  EXPECT_NEAR(vr.vx_m_s / f, 0.0141, 5e-5 + 1e-5);
  EXPECT_NEAR((vl.vx_m_s - vr.vx_m_s) / f, 0.0004, 5e-5);
  // Zero pitch, constant roll over a non-rotating Earth: no transverse IMV along the array
  // (002 §4.2, position 4 of fig 3.2).
  EXPECT_NEAR(vl.vz_m_s, 0.0, 1e-9);
  EXPECT_NEAR(vr.vz_m_s, 0.0, 1e-9);
}

// Orekit YawCompensationTest (CS-SI/Orekit, src/test/java/org/orekit/attitudes/
// YawCompensationTest.java): 2008-04-07, circular orbit a = 7178 km, i = 50 deg, RAAN 270 deg
// (EME2000), NadirPointing on the ellipsoid a = 6378136.46 m, 1/f = 298.257222101, yaw
// compensation -3.206 deg (+-0.003) near the ascending node: the yaw that zeroes the transverse
// image motion at the centre with the pointing law's own rate. Orekit's nadir is geodetic: our
// zero-pitch law at roll 0 with the geodetic vertical solves exactly that condition.
// Signs: Orekit's yaw turns about its +Z, the nadir; our program yaw (002 eq 3.2) about +Y, the
// local up. So Orekit's -3.206 deg is +3.206 deg here. Physically: at the ascending node of a
// prograde orbit the ground drifts east under the track, the image moves to the left of the
// flight, and the columns must turn left (positive about up); at the descending node, right.
TEST(OrekitYawCompensation, ZeroPitchAtRollZeroGivesTheReferenceYaw) {
  const Mission m = circularMission(7178.0 - 6378.137, 50.0);
  const double period_s = 2.0 * M_PI * std::sqrt(std::pow(7178e3, 3) / 3.986004418e14);
  const GuidanceEnvironment env(m, 0.0, period_s, Ellipsoid(6378136.46, 1.0 / 298.257222101));
  auto yawAt = [&](const Eigen::Quaterniond& q_cam_from_ecef, double t_s) {
    const SpacecraftSample s = env.at(t_s);
    const ProgramAngles a = programAnglesFrom(s.R_orbital_from_eci * s.R_ecef_from_eci.transpose() *
                                              q_cam_from_ecef.toRotationMatrix().transpose());
    return a.yaw_rad * kRadToDeg;
  };
  const SpacecraftSample s = env.at(0.0);
  const ZeroPitchLaw geodetic(env, 0.0, 0.0, 10.0, VerticalKind::Geodetic);
  EXPECT_NEAR(yawAt(geodetic.q_cam_from_ecef(0.0), 0.0), -(-3.206), 0.005);  // measured +3.2068

  // The descending node, half an orbit later: the same magnitude, the other sign.
  const double t_desc = 0.5 * period_s;
  const ZeroPitchLaw descending(env, 0.0, t_desc, t_desc + 10.0, VerticalKind::Geodetic);
  EXPECT_NEAR(yawAt(descending.q_cam_from_ecef(t_desc), t_desc), -3.206, 0.01);

  // The seed's geocentric orbital frame turns differently from the geodetic vertical (the
  // deflection of the vertical changes with latitude, fastest at the equator): 3.227 deg.
  const ZeroPitchLaw geocentric(env, 0.0, 0.0, 10.0, VerticalKind::Geocentric);
  EXPECT_NEAR(yawAt(geocentric.q_cam_from_ecef(0.0), 0.0), 3.227, 0.002);

  // Eq 3.22 (a sight line that does not turn inertially, W_zp = 0) is far off, about 2.85 deg:
  // the trap of doc/models.md §5.2.
  const double yaw322 = yawAt(trackStartAttitude(env, s, 0.0, 0.0, std::nullopt), 0.0);
  EXPECT_NEAR(yaw322, 2.85, 0.05);
  EXPECT_GT(3.206 - yaw322, 0.3);
}

}  // namespace vizir
