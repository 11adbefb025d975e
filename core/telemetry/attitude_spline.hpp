// C2 attitude interpolation through MRPs (001, "animation"): the MRP vector sigma of each
// sample (001 eq 2) is interpolated by the clamped C2 cubic spline (core/math/cubic_spline.hpp)
// and turned back into q and w (001 eq 3). Shadow sets: consecutive samples take the set nearest
// the previous one (sign continuity of q); when that set leaves the unit ball (a rotation past
// 180 deg from the reference) the spline piece ends there and a new one starts on the shadow set,
// both clamped at the shared sample with sigma' of the same w (001 eq 4), so attitude and rate
// stay continuous across the switch. The attitude is q_body_from_eci; w_body_eci in body axes.
#pragma once

#include <vector>

#include <Eigen/Geometry>

#include "core/math/cubic_spline.hpp"

namespace vizir {

struct AttitudeKinematicState {
  Eigen::Quaterniond q_body_from_eci = Eigen::Quaterniond::Identity();
  Eigen::Vector3d w_body_eci_rad_s = Eigen::Vector3d::Zero();
};

class AttitudeSpline {
 public:
  AttitudeSpline() = default;
  /// Times strictly increasing (at least two). With `rates_known`, w at the samples clamps the
  /// ends and the shadow-set switches; without, the slopes there come from the MRP samples
  /// (quartic through 5 knots, core/math/cubic_spline.hpp endSlope).
  AttitudeSpline(const std::vector<double>& t_s, const std::vector<AttitudeKinematicState>& samples,
                 bool rates_known = true);
  AttitudeKinematicState at(double t_s) const;  ///< clamped to the span
  double t0_s() const { return pieces_.front().t0_s(); }
  double t1_s() const { return pieces_.back().t1_s(); }
  bool empty() const { return pieces_.empty(); }
  size_t pieces() const { return pieces_.size(); }

 private:
  std::vector<CubicSpline3> pieces_;  ///< consecutive, sharing their end knots
};

/// Rate from two attitudes dt apart (constant-rate rotation between them), body axes.
Eigen::Vector3d rateBetween(const Eigen::Quaterniond& q0, const Eigen::Quaterniond& q1, double dt_s);

}  // namespace vizir
