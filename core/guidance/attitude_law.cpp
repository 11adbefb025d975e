#include "core/guidance/attitude_law.hpp"

#include <cmath>

#include "core/math/finite_difference.hpp"
#include "core/math/quaternion_kinematics.hpp"

namespace vizir {
namespace {

AttitudeNode differentiate(const AttitudeLaw& law, double t) {
  const double h = kStencilStep_s;
  const Eigen::Vector4d q0 = toWxyz(law.q_cam_from_ecef(t));
  auto at = [&](double dt) {
    Eigen::Vector4d q = toWxyz(law.q_cam_from_ecef(t + dt));
    return q.dot(q0) < 0.0 ? Eigen::Vector4d(-q) : q;
  };
  const Eigen::Vector4d qm2 = at(-2 * h), qm1 = at(-h), qp1 = at(h), qp2 = at(2 * h);
  // Fourth-order central stencils for the first and second derivatives.
  const Eigen::Vector4d dq = centralFirstDerivative(qm2, qm1, qp1, qp2, h);
  const Eigen::Vector4d ddq = centralSecondDerivative(qm2, qm1, q0, qp1, qp2, h);
  AttitudeNode n;
  n.t_s = t;
  n.q = fromWxyz(q0);
  n.w_rad_s = angularVelocityFromQuatRate(q0, dq);
  n.eps_rad_s2 = angularAccelerationFromQuat(q0, dq, ddq);
  return n;
}

}  // namespace

AttitudeTrack sampleLaw(const AttitudeLaw& law, double t0_s, double t1_s, double node_step_s) {
  const int n = std::max(1, static_cast<int>(std::ceil((t1_s - t0_s) / node_step_s - 1e-9)));
  const double h = (t1_s - t0_s) / n;
  std::vector<AttitudeNode> nodes;
  nodes.reserve(n + 1);
  for (int k = 0; k <= n; ++k) nodes.push_back(differentiate(law, k == n ? t1_s : t0_s + k * h));
  return AttitudeTrack(nodes);
}

}  // namespace vizir
