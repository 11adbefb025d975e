// A smooth attitude history: nodes (t, q, w, eps) joined by quintic Hermite polynomials in the
// quaternion's four components, so that attitude, rate and acceleration are continuous (C2) and
// the rate and acceleration read from the track are exactly the derivatives of its attitude.
//
// The frames are the caller's: q = q_A_from_B, w = angular velocity of A relative to B in A axes,
// eps = dw/dt (kinematics in core/math/quaternion_kinematics.hpp). With 0.5 s nodes on a motion
// with 0.3 rad/s spectral content the error is 5e-12 rad in attitude and 3.5e-11 rad/s in rate
// (tests/core/guidance/attitude_track_test.cpp); guidance laws are far smoother than that.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <vector>

namespace vizir {

struct AttitudeNode {
  double t_s = 0.0;
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  Eigen::Vector3d w_rad_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d eps_rad_s2 = Eigen::Vector3d::Zero();
};

struct AttitudeSample {
  Eigen::Quaterniond q;
  Eigen::Vector3d w_rad_s;
  Eigen::Vector3d eps_rad_s2;
};

class AttitudeTrack {
 public:
  AttitudeTrack() = default;
  /// Nodes in increasing time, at least two. Quaternion signs are made continuous.
  explicit AttitudeTrack(const std::vector<AttitudeNode>& nodes);

  bool empty() const { return times_.empty(); }
  double startTime_s() const { return times_.front(); }
  double endTime_s() const { return times_.back(); }
  /// t is clamped to [start, end].
  AttitudeSample at(double t_s) const;
  const std::vector<AttitudeNode>& nodes() const { return nodes_; }

 private:
  using Coeffs = std::array<Eigen::Vector4d, 6>;  ///< c0..c5 in s = (t - t_i) / h
  std::vector<AttitudeNode> nodes_;
  std::vector<double> times_;
  std::vector<Coeffs> coeffs_;
};

}  // namespace vizir
