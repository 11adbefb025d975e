#include "core/frames/orbital_frame.hpp"

#include "core/util/errors.hpp"

namespace vizir {

Eigen::Matrix3d R_orbital_from_frame(const Eigen::Vector3d& r_m, const Eigen::Vector3d& v_m_s) {
  const Eigen::Vector3d h = r_m.cross(v_m_s);
  const double rn = r_m.norm(), hn = h.norm();
  if (!(rn > 0.0) || !(hn > 1e-12 * rn * v_m_s.norm()))
    throw InputError("orbital frame: r is zero or parallel to v");
  const Eigen::Vector3d y = r_m / rn;        // 002 §2.1.4: Y_o along r
  const Eigen::Vector3d z = -h / hn;         // right-handed completion: Z_o = X_o x Y_o = -h^
  const Eigen::Vector3d x = y.cross(z);      // = (h x r)/|h x r|, in plane, toward the motion
  Eigen::Matrix3d R;
  R.row(0) = x.transpose();
  R.row(1) = y.transpose();
  R.row(2) = z.transpose();
  return R;
}

Eigen::Quaterniond q_orbital_from_frame_triad(const Eigen::Vector3d& r_m,
                                              const Eigen::Vector3d& v_m_s) {
  // TRIAD: the triad built in F from the observations (t1 = r^, the exact one; t2 = -h^
  // orthogonalised against t1; t3 = t1 x t2) is mapped onto the same triad in orbital axes
  // (b1 = Y_o, b2 = Z_o, b3 = b1 x b2 = X_o): R_orbital_from_F = [b1 b2 b3] [t1 t2 t3]^T.
  const Eigen::Vector3d h = r_m.cross(v_m_s);
  const double rn = r_m.norm(), hn = h.norm();
  if (!(rn > 0.0) || !(hn > 1e-12 * rn * v_m_s.norm()))
    throw InputError("orbital frame (TRIAD): r is zero or parallel to v");
  const Eigen::Vector3d t1 = r_m / rn;
  const Eigen::Vector3d t2 = (-h / hn - (-h / hn).dot(t1) * t1).normalized();
  const Eigen::Vector3d t3 = t1.cross(t2);
  const Eigen::Vector3d b1(0, 1, 0), b2(0, 0, 1), b3 = b1.cross(b2);  // Y_o, Z_o, X_o
  Eigen::Matrix3d B, T;
  B << b1, b2, b3;
  T << t1, t2, t3;
  const Eigen::Matrix3d R = B * T.transpose();
  Eigen::Quaterniond q(R);
  q.normalize();
  if (q.w() < 0) q.coeffs() *= -1.0;
  return q;
}

}  // namespace vizir
