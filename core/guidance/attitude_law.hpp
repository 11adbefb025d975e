// One interface for every guidance law: the camera attitude relative to the Earth as a function
// of time. Rates and accelerations are not the law's business: sampleLaw() differentiates the
// attitude (5-point stencils, error ~1e-13 rad/s) at nodes and joins the nodes into a C2
// AttitudeTrack, so that the rate and acceleration published are exactly those of the attitude
// published (001: Lambda' = Lambda o w / 2 holds along the track by construction).
//
// Laws compose as Orekit's do: a ground-pointing law fixes the boresight on a ground point (its
// target()), and a yaw choice is a decorator that turns the camera about that boresight
// (OptimalPathLaw, CentreYawCompensation), so that the decorator's target is its base's.
#pragma once

#include <Eigen/Geometry>
#include <optional>

#include "core/guidance/attitude_track.hpp"

namespace vizir {

/// The ground point a law keeps on the boresight (Orekit's GroundPointing target).
struct GroundTarget {
  Eigen::Vector3d point_ecef_m = Eigen::Vector3d::Zero();
  std::optional<double> range_m;       ///< from the spacecraft, where the law computed it
  std::optional<double> arc_length_m;  ///< along the route, for a law that follows one
};

class AttitudeLaw {
 public:
  virtual ~AttitudeLaw() = default;
  /// Camera attitude relative to ECEF. Valid on [validFrom_s(), validTo_s()], which covers the
  /// route with a margin for the differentiation stencils. Throws NoSolutionError where the
  /// geometry has no answer (the sight misses the Earth, the route leaves the field of regard).
  virtual Eigen::Quaterniond q_cam_from_ecef(double t_s) const = 0;
  virtual double validFrom_s() const = 0;
  virtual double validTo_s() const = 0;
  /// The ground point on the boresight at t; nullopt for a law that aims at none (a free scan).
  virtual std::optional<GroundTarget> target(double /*t_s*/) const { return std::nullopt; }
  /// Camera axes in ECEF (columns X, Y, Z = boresight); a law that builds them directly returns
  /// them exactly, the others from q_cam_from_ecef.
  virtual Eigen::Matrix3d R_ecef_from_cam(double t_s) const {
    return q_cam_from_ecef(t_s).toRotationMatrix().transpose();
  }
};

/// Step of the differentiation stencil, s; laws must be valid 2 * this beyond the route.
/// 0.2 s keeps the truncation below 2e-11 rad/s for rates up to 0.05 rad/s while amplifying
/// rounding noise in the attitude by only ~6 (rate) and ~90 (acceleration) per second.
constexpr double kStencilStep_s = 0.2;

/// Nodes every `node_step_s` over [t0_s, t1_s] (the last node at t1 exactly), each with the
/// attitude and its derivatives, joined into a track of q_cam_from_ecef and w_cam_ecef.
AttitudeTrack sampleLaw(const AttitudeLaw& law, double t0_s, double t1_s, double node_step_s);

}  // namespace vizir
