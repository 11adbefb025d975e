#include "core/guidance/mrp_fit.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/math/mrp.hpp"
#include "core/math/quaternion_kinematics.hpp"

namespace vizir {

Eigen::Vector3d MrpInterval::sigma(double t_s, int d) const {
  const double t = t_s - t0_s;
  Eigen::Vector3d out = Eigen::Vector3d::Zero();
  for (int s = 7; s >= d; --s) {
    double fall = 1.0;
    for (int j = 0; j < d; ++j) fall *= s - j;
    out = out * t + fall * a[s];
  }
  return out;
}

MrpInterval fitMrpInterval(double t0_s, double T, const std::array<AttitudeSample, 4>& n) {
  std::array<Eigen::Vector3d, 4> sg;
  for (int p = 0; p < 4; ++p) sg[p] = mrpFromQuaternion(n[p].q);
  // End derivatives (eqs 4, 5), in units of T: d/dtau = T d/dt.
  const Eigen::Vector3d sd1 = mrpRate(sg[0], n[0].w_rad_s), sd4 = mrpRate(sg[3], n[3].w_rad_s);
  const Eigen::Vector3d sdd1 = mrpSecondDerivative(sg[0], sd1, n[0].w_rad_s, n[0].eps_rad_s2);
  const Eigen::Vector3d sdd4 = mrpSecondDerivative(sg[3], sd4, n[3].w_rad_s, n[3].eps_rad_s2);
  std::array<Eigen::Vector3d, 8> a;
  a[0] = sg[0];
  a[1] = T * sd1;
  a[2] = 0.5 * T * T * sdd1;  // eq 7
  const double t2 = 1.0 / 3.0, t3 = 2.0 / 3.0, t4 = 1.0;
  auto lowAt = [&](double t) { return a[0] + a[1] * t + a[2] * t * t; };
  Eigen::Matrix<double, 3, 5> B;
  B.col(0) = (sg[1] - lowAt(t2)) / std::pow(t2, 3);  // eq 8
  B.col(1) = (sg[2] - lowAt(t3)) / std::pow(t3, 3);
  B.col(2) = (sg[3] - lowAt(t4)) / std::pow(t4, 3);  // eq 9
  B.col(3) = (T * sd4 - (a[1] + 2.0 * a[2] * t4)) / (t4 * t4);
  B.col(4) = (T * T * sdd4 - 2.0 * a[2]) / t4;
  auto powers = [](double t) {
    return Eigen::Matrix<double, 5, 1>(1.0, t, t * t, t * t * t, t * t * t * t);
  };
  Eigen::Matrix<double, 5, 5> C;
  C.col(0) = powers(t2);
  C.col(1) = powers(t3);
  C.col(2) = powers(t4);
  C.col(3) = Eigen::Matrix<double, 5, 1>(3, 4, 5, 6, 7).asDiagonal() * powers(t4);
  C.col(4) = Eigen::Matrix<double, 5, 1>(6, 12, 20, 30, 42).asDiagonal() * powers(t4);
  const Eigen::Matrix<double, 3, 5> A = B * C.inverse();  // [a3..a7] = B C^-1
  for (int s = 3; s <= 7; ++s) a[s] = A.col(s - 3);
  MrpInterval out;
  out.t0_s = t0_s;
  out.t1_s = t0_s + T;
  for (int s = 0; s <= 7; ++s) out.a[s] = a[s] / std::pow(T, s);
  return out;
}

MrpRepresentation::MrpRepresentation(const InertialMotion& motion, double t0_s, double t1_s,
                                     double interval_s) {
  if (!(interval_s > 0.0) || !(t1_s > t0_s))
    throw std::invalid_argument("MrpRepresentation: positive interval and span");
  for (double a = t0_s; a < t1_s - 1e-9;) {
    const double b = std::min(t1_s, a + interval_s);
    const double T = b - a;
    std::array<AttitudeSample, 4> n;
    for (int p = 0; p < 4; ++p) n[p] = motion(a + T * p / 3.0);
    // Sign of the middle of the interval with l0 >= 0; the nodes aligned to it.
    Eigen::Quaterniond mid = motion(a + 0.5 * T).q;
    if (mid.w() < 0.0) mid.coeffs() *= -1.0;
    for (auto& s : n)
      if (s.q.dot(mid) < 0.0) s.q.coeffs() *= -1.0;
    intervals_.push_back(fitMrpInterval(a, T, n));
    a = b;
  }
}

AttitudeSample MrpRepresentation::at(double t_s) const {
  const double t = std::clamp(t_s, intervals_.front().t0_s, intervals_.back().t1_s);
  auto it = std::upper_bound(intervals_.begin(), intervals_.end(), t,
                             [](double x, const MrpInterval& iv) { return x < iv.t0_s; });
  const MrpInterval& iv = *(it == intervals_.begin() ? it : it - 1);
  const Eigen::Vector3d s = iv.sigma(t), sd = iv.sigma(t, 1), sdd = iv.sigma(t, 2);
  AttitudeSample out;
  out.q = quaternionFromMrp(s);
  out.w_rad_s = angularVelocityFromMrp(s, sd);
  out.eps_rad_s2 = angularAccelerationFromMrp(s, sd, sdd);
  return out;
}

void mrpErrors(const AttitudeSample& exact, const AttitudeSample& approx, Eigen::Vector3d* dphi,
               Eigen::Vector3d* dw) {
  const Eigen::Quaterniond E = exact.q.conjugate() * approx.q;
  const double e0 = E.w();
  const Eigen::Vector3d e = E.vec();
  *dphi = -2.0 * e0 * e;
  const Eigen::Matrix3d ex = skew(e);
  const Eigen::Matrix3d R = Eigen::Matrix3d::Identity() + 2.0 * e0 * ex + 2.0 * ex * ex;
  *dw = exact.w_rad_s - R * approx.w_rad_s;
}

MrpFitErrors MrpRepresentation::errors(const InertialMotion& motion, double step_s) const {
  MrpFitErrors out;
  auto check = [&](double t) {
    Eigen::Vector3d dphi, dw;
    mrpErrors(motion(t), at(t), &dphi, &dw);
    if (dphi.norm() > out.max_angle_rad) out.max_angle_rad = dphi.norm(), out.at_angle_s = t;
    if (dw.norm() > out.max_rate_rad_s) out.max_rate_rad_s = dw.norm(), out.at_rate_s = t;
  };
  for (const MrpInterval& iv : intervals_) {
    const int n = std::max(1, static_cast<int>(std::ceil((iv.t1_s - iv.t0_s) / step_s)));
    for (int k = 0; k <= n; ++k) check(iv.t0_s + (iv.t1_s - iv.t0_s) * k / n);
  }
  return out;
}

}  // namespace vizir
