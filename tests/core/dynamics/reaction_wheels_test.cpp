#include <gtest/gtest.h>

#include <cmath>

#include "core/dynamics/ideal_torquer.hpp"
#include "core/dynamics/reaction_wheels.hpp"
#include "core/util/errors.hpp"

namespace vizir {
namespace {

ReactionWheelConfig config(std::vector<Eigen::Vector3d> axes) {
  ReactionWheelConfig c;
  c.axes_body = std::move(axes);
  c.max_torque_N_m = 1e-3;
  c.max_momentum_N_m_s = 0.01;
  c.min_torque_N_m = 1e-7;
  return c;
}

TEST(ReactionWheels, PyramidAxesAreUnitAndTilted) {
  const auto axes = pyramidWheelAxes(54.7356, 2);
  ASSERT_EQ(axes.size(), 4u);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto& a : axes) {
    EXPECT_NEAR(a.norm(), 1.0, 1e-15);
    EXPECT_NEAR(std::acos(a.z()) * 180.0 / M_PI, 54.7356, 1e-9);
    sum += a;
  }
  EXPECT_NEAR(sum.x(), 0.0, 1e-15);
  EXPECT_NEAR(sum.y(), 0.0, 1e-15);
  EXPECT_THROW(pyramidWheelAxes(0.0), InputError);
}

TEST(ReactionWheels, DistributionReproducesTheCommandOrthogonalAndPyramid) {
  const Eigen::Vector3d m(2e-4, -3e-4, 1e-4);
  for (const auto& axes : {orthogonalWheelAxes(), pyramidWheelAxes(30.0, 0)}) {
    const ReactionWheelArray w(config(axes));
    const WheelCommand c = w.distribute(m);
    EXPECT_FALSE(c.saturated);
    EXPECT_LT((c.body_torque_N_m - m).norm(), 1e-18);
    EXPECT_LT((w.bodyTorque(c.motor_torque_N_m) - m).norm(), 1e-18);
  }
}

TEST(ReactionWheels, SaturationScalesTheWholeCommandKeepingDirection) {
  const ReactionWheelArray w(config(pyramidWheelAxes(40.0)));
  const Eigen::Vector3d m(3e-3, -1e-3, 2e-3);
  const WheelCommand c = w.distribute(m);
  EXPECT_TRUE(c.saturated);
  EXPECT_NEAR(c.motor_torque_N_m.cwiseAbs().maxCoeff(), 1e-3, 1e-18);
  EXPECT_NEAR(c.body_torque_N_m.normalized().dot(m.normalized()), 1.0, 1e-12);
  EXPECT_LT(c.body_torque_N_m.norm(), m.norm());
}

TEST(ReactionWheels, DeadBandZeroesSmallWheelTorques) {
  const ReactionWheelArray w(config(orthogonalWheelAxes()));
  const WheelCommand c = w.distribute(Eigen::Vector3d(5e-8, -9e-8, 2e-7));
  EXPECT_EQ(c.motor_torque_N_m(0), 0.0);
  EXPECT_EQ(c.motor_torque_N_m(1), 0.0);
  EXPECT_NEAR(c.motor_torque_N_m(2), -2e-7, 1e-22);
  EXPECT_EQ(w.distribute(Eigen::Vector3d(5e-8, 5e-8, -5e-8)).body_torque_N_m, Eigen::Vector3d::Zero());
}

TEST(ReactionWheels, MomentumLimitStopsFurtherAcceleration) {
  const ReactionWheelArray w(config(orthogonalWheelAxes()));
  WheelVector h(3), tau(3);
  h << 0.01, -0.01, 0.005;
  tau << 1e-4, -1e-4, 1e-4;
  bool limited = false;
  WheelVector rate = w.momentumRate(tau, h, &limited);
  EXPECT_TRUE(limited);
  EXPECT_EQ(rate(0), 0.0);
  EXPECT_EQ(rate(1), 0.0);
  EXPECT_EQ(rate(2), 1e-4);
  tau << -1e-4, 1e-4, 0.0;  // back off the limit is allowed
  limited = false;
  rate = w.momentumRate(tau, h, &limited);
  EXPECT_FALSE(limited);
  EXPECT_EQ(rate(0), -1e-4);
  EXPECT_EQ(rate(1), 1e-4);
}

TEST(ReactionWheels, RejectsDegenerateAxes) {
  EXPECT_THROW(ReactionWheelArray(config({Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                                          Eigen::Vector3d(1, 1, 0)})),
               InputError);
  EXPECT_THROW(ReactionWheelArray(config({Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY()})), InputError);
}

TEST(IdealTorquer, LimitAndDeadBandPerAxis) {
  const IdealTorquer t{1e-3, 1e-7};
  bool sat = false;
  const Eigen::Vector3d small = t.apply(Eigen::Vector3d(9e-8, -9e-8, 0.0), &sat);
  EXPECT_EQ(small, Eigen::Vector3d::Zero());
  EXPECT_FALSE(sat);
  const Eigen::Vector3d big = t.apply(Eigen::Vector3d(4e-3, -2e-3, 1e-3), &sat);
  EXPECT_TRUE(sat);
  EXPECT_NEAR(big.cwiseAbs().maxCoeff(), 1e-3, 1e-18);
  EXPECT_NEAR(big.normalized().dot(Eigen::Vector3d(4, -2, 1).normalized()), 1.0, 1e-12);
}

}  // namespace
}  // namespace vizir
