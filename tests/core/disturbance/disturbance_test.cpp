#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Eigenvalues>

#include "core/disturbance/aerodynamic.hpp"
#include "core/disturbance/disturbance_model.hpp"
#include "core/disturbance/exponential_atmosphere.hpp"
#include "core/disturbance/gravity_gradient.hpp"
#include "core/disturbance/magnetic_dipole.hpp"
#include "core/earth/constants.hpp"

namespace vizir {
namespace {

Eigen::Matrix3d seed_inertia() {
  Eigen::Matrix3d j;
  j << 0.7, 0.002, 0.005, 0.002, 0.579, 0.009, 0.005, 0.009, 0.5;
  return j;
}

TEST(GravityGradient, ZeroAlongPrincipalAxes) {
  const Eigen::Matrix3d j = seed_inertia();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(j);
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d r = 7e6 * es.eigenvectors().col(i);
    EXPECT_LT(gravity_gradient_torque_N_m(j, r).norm(), 1e-22);
  }
  // ...and not zero along a body axis, since J is not diagonal.
  EXPECT_GT(gravity_gradient_torque_N_m(j, Eigen::Vector3d(7e6, 0, 0)).norm(), 1e-11);
}

TEST(GravityGradient, MatchesHandComputation) {
  // J = diag(1, 2, 3), r = R (1, 1, 0)/sqrt 2: r x J r = (0, 0, R^2/2), torque = 1.5 mu / R^3 z.
  const Eigen::Matrix3d j = Eigen::Vector3d(1, 2, 3).asDiagonal();
  const double r = 7e6;
  const Eigen::Vector3d m = gravity_gradient_torque_N_m(j, r * Eigen::Vector3d(1, 1, 0).normalized());
  EXPECT_NEAR(m.x(), 0.0, 1e-20);
  EXPECT_NEAR(m.y(), 0.0, 1e-20);
  EXPECT_NEAR(m.z(), 1.5 * kEarthMu_m3_s2 / (r * r * r), 1e-18);
  EXPECT_NEAR(m.z(), 1.7433e-6, 1e-9);
}

TEST(Aerodynamic, TorqueDirectionAndMagnitude) {
  AerodynamicConfig c;
  c.area_m2 = 0.2;
  c.cd = 2.0;
  c.cp_offset_body_m = Eigen::Vector3d(0, 0, 0.1);
  const double rho = 1e-12;
  const Eigen::Vector3d v(7500, 0, 0);
  const Eigen::Vector3d f = aerodynamic_force_N(c, rho, v);
  EXPECT_LT(f.x(), 0.0);  // drag opposes the relative velocity
  const Eigen::Vector3d m = aerodynamic_torque_N_m(c, rho, v);
  // r_cp = +z, F = -x  =>  M = z x (-x) = -y, |M| = 0.1 * 1/2 rho Cd S v^2
  EXPECT_NEAR(m.y(), -0.1 * 0.5 * rho * 2.0 * 0.2 * 7500.0 * 7500.0, 1e-18);
  EXPECT_NEAR(m.x(), 0.0, 1e-20);
  EXPECT_NEAR(m.z(), 0.0, 1e-20);
  // Seed 000 form: -rho Cx S v^2 r_a (e_a x e_v)/2.
  const Eigen::Vector3d seed = -rho * c.cd * c.area_m2 * v.squaredNorm() * 0.1 *
                               Eigen::Vector3d::UnitZ().cross(v.normalized()) / 2.0;
  EXPECT_LT((seed - m).norm(), 1e-20);
  // Centre of pressure on the velocity line: no torque.
  c.cp_offset_body_m = Eigen::Vector3d(0.05, 0, 0);
  EXPECT_LT(aerodynamic_torque_N_m(c, rho, v).norm(), 1e-22);
}

TEST(ExponentialAtmosphere, TableValuesAndContinuity) {
  EXPECT_NEAR(exponentialAtmosphereDensity_kg_m3(600e3), 1.454e-13, 1e-17);
  EXPECT_NEAR(exponentialAtmosphereDensity_kg_m3(0.0), 1.225, 1e-12);
  for (double h_km : {25.0, 100.0, 150.0, 500.0, 600.0, 700.0, 900.0}) {
    const double below = exponentialAtmosphereDensity_kg_m3(h_km * 1e3 - 1e-3);
    const double above = exponentialAtmosphereDensity_kg_m3(h_km * 1e3 + 1e-3);
    EXPECT_NEAR(below / above, 1.0, 0.02) << h_km;  // the table is continuous to ~1 %
  }
  double prev = 2.0;
  for (double h = 0; h < 1200e3; h += 10e3) {
    const double rho = exponentialAtmosphereDensity_kg_m3(h);
    EXPECT_LT(rho, prev);
    prev = rho;
  }
}

TEST(MagneticDipole, PoleAndEquatorMagnitudes) {
  const double r = 7e6;
  const double ar3 = std::pow(kIgrfReferenceRadius_m / r, 3);
  const double g = std::sqrt(kIgrf2020_g10_T * kIgrf2020_g10_T +
                             kIgrf2020_g11_T * kIgrf2020_g11_T +
                             kIgrf2020_h11_T * kIgrf2020_h11_T);
  // Along the dipole axis |B| = 2 g (a/r)^3, on its equator g (a/r)^3.
  const Eigen::Vector3d axis =
      Eigen::Vector3d(kIgrf2020_g11_T, kIgrf2020_h11_T, kIgrf2020_g10_T).normalized();
  EXPECT_NEAR(dipole_field_ecef_T(r * axis).norm(), 2.0 * g * ar3, 1e-15);
  EXPECT_NEAR(dipole_field_ecef_T(r * axis.unitOrthogonal()).norm(), g * ar3, 1e-15);
  // Geographic north pole: field points down (into the Earth), ~ 5e-5 T at 7000 km
  const Eigen::Vector3d b = dipole_field_ecef_T(Eigen::Vector3d(0, 0, r));
  EXPECT_LT(b.z(), 0.0);
  EXPECT_GT(b.norm(), 3e-5);
  EXPECT_LT(b.norm(), 6e-5);
  EXPECT_LT((magnetic_torque_N_m(Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(1e-5, 0, 0)) -
             Eigen::Vector3d(0, 1e-5, 0)).norm(), 1e-20);
}

TEST(DisturbanceModel, SwitchesAndRelativeVelocity) {
  SpacecraftSpec sc;
  DisturbancesSpec d;
  d.gravity_gradient = true;
  d.aerodynamic = true;
  d.magnetic = true;
  sc.residual_dipole_A_m2 = {0.1, 0.0, 0.0};
  const DisturbanceModel m = DisturbanceModel::fromSpec(sc, d);
  OrbitEnvironment env;
  env.r_eci_m = Eigen::Vector3d(6978137.0, 0, 0);
  env.v_eci_m_s = Eigen::Vector3d(0, 7557.0, 0);
  const DisturbanceEnvironment de = m.prepare(env);
  EXPECT_NEAR(de.v_rel_eci_m_s.y(), 7557.0 - kEarthRate_rad_s * 6978137.0, 1e-9);
  EXPECT_NEAR(de.density_kg_m3, exponentialAtmosphereDensity_kg_m3(600e3), 1e-18);
  const DisturbanceTorques t = m.evaluate(Eigen::Matrix3d::Identity(), de);
  EXPECT_GT(t.gravity_gradient_N_m.norm(), 0.0);
  EXPECT_GT(t.aerodynamic_N_m.norm(), 0.0);  // default cp offset (0.05, 0, 0) m, v along y
  EXPECT_GT(t.magnetic_N_m.norm(), 0.0);
  EXPECT_LT((t.total_N_m() - t.gravity_gradient_N_m - t.aerodynamic_N_m - t.magnetic_N_m).norm(), 1e-20);
  d.gravity_gradient = d.aerodynamic = d.magnetic = false;
  const DisturbanceModel off = DisturbanceModel::fromSpec(sc, d);
  EXPECT_EQ(off.evaluate(Eigen::Matrix3d::Identity(), off.prepare(env)).total_N_m(), Eigen::Vector3d::Zero());
}

}  // namespace
}  // namespace vizir
