#include "core/telemetry/attitude_spline.hpp"

#include <algorithm>
#include <utility>

#include "core/math/mrp_body.hpp"
#include "core/util/errors.hpp"

namespace vizir {

Eigen::Vector3d rateBetween(const Eigen::Quaterniond& q0, const Eigen::Quaterniond& q1, double dt_s) {
  // q1 = exp(-w dt / 2) (x) q0 (quaternion_kinematics.hpp), so w = -rotvec(q1 q0*) / dt.
  Eigen::Quaterniond d = q1 * q0.conjugate();
  if (d.w() < 0.0) d.coeffs() = -d.coeffs();
  const Eigen::AngleAxisd aa(d);
  return -aa.angle() * aa.axis() / dt_s;
}

AttitudeSpline::AttitudeSpline(const std::vector<double>& t_s,
                               const std::vector<AttitudeKinematicState>& samples, bool rates_known) {
  const size_t n = t_s.size();
  if (n < 2 || samples.size() != n) throw InputError("attitude spline: need at least two samples");
  // The current piece's knots, room for every sample left (no growth copies on long runs),
  // moved into the piece when it ends.
  std::vector<double> kt;
  std::vector<Eigen::Vector3d> ks;
  kt.reserve(n);
  ks.reserve(n);
  kt.push_back(t_s[0]);
  ks.push_back(mrp_body::mrpFromQuat(samples[0].q_body_from_eci));
  // Slope at the piece's start: from w, or from the first knots of the piece (set when its
  // second knot is known, see below).
  Eigen::Vector3d d0 = mrp_body::mrpRate(ks[0], samples[0].w_body_eci_rad_s);
  bool d0_from_data = !rates_known;
  for (size_t k = 1; k < n; ++k) {
    Eigen::Vector3d s = mrp_body::mrpFromQuat(samples[k].q_body_from_eci);
    if (s.squaredNorm() > 0.0 && (mrp_body::mrpShadow(s) - ks.back()).norm() < (s - ks.back()).norm())
      s = mrp_body::mrpShadow(s);  // continuity with the previous sample's set
    kt.push_back(t_s[k]);
    ks.push_back(s);
    const bool last = k + 1 == n;
    if (s.norm() > 1.0 || last) {
      const Eigen::Vector3d dn = rates_known ? mrp_body::mrpRate(s, samples[k].w_body_eci_rad_s) : endSlope(kt, ks, false);
      if (d0_from_data) d0 = endSlope(kt, ks, true);
      kt.shrink_to_fit();  // a piece that ends early gives back the room for the rest
      ks.shrink_to_fit();
      pieces_.emplace_back(std::move(kt), std::move(ks), d0, dn);
      if (last) break;
      const Eigen::Vector3d w = mrp_body::angularVelocityFromMrpRate(s, dn);  // the same rate on both sides
      const Eigen::Vector3d sh = mrp_body::mrpShadow(s);
      kt = std::vector<double>();
      ks = std::vector<Eigen::Vector3d>();
      kt.reserve(n - k);
      ks.reserve(n - k);
      kt.push_back(t_s[k]);
      ks.push_back(sh);
      d0 = mrp_body::mrpRate(sh, w);
      d0_from_data = false;
    }
  }
}

AttitudeKinematicState AttitudeSpline::at(double t_s) const {
  auto it = std::lower_bound(pieces_.begin(), pieces_.end(), t_s,
                             [](const CubicSpline3& p, double t) { return p.t1_s() < t; });
  if (it == pieces_.end()) --it;
  const Hermite3d h = it->at(t_s);
  return AttitudeKinematicState{mrp_body::quatFromMrp(h.p), mrp_body::angularVelocityFromMrpRate(h.p, h.dp)};
}

}  // namespace vizir
