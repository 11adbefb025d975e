#include "core/frames/earth_rotation.hpp"

#include <cmath>
#include <erfa.h>

#include "core/earth/constants.hpp"
#include "core/util/errors.hpp"

namespace vizir {
namespace {

using Vec9 = Eigen::Matrix<double, 9, 1>;

Eigen::Matrix3d fromErfa(const double m[3][3]) {
  Eigen::Matrix3d r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = m[i][j];
  return r;
}

}  // namespace

EarthRotation::EarthRotation(const MissionClock& clock, double node_step_s)
    : clock_(clock), step_s_(node_step_s) {
  if (!(node_step_s > 0.0 && node_step_s <= 3600.0))
    throw InputError("EarthRotation: node step must be in (0, 3600] s");
}

EarthRotation::EarthRotation(const JulianDate2& epoch_utc, double node_step_s)
    : EarthRotation(MissionClock(epoch_utc), node_step_s) {}

Vec9 EarthRotation::computeNode(long k) const {
  const JulianDate2 tt = clock_.tt(static_cast<double>(k) * step_s_);
  double rc2i[3][3];
  eraC2i06a(tt.jd1, tt.jd2, rc2i);
  Vec9 v;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) v(3 * i + j) = rc2i[i][j];
  return v;
}

void EarthRotation::prepare(double t0_s, double t1_s) {
  if (!(t1_s >= t0_s)) throw InputError("EarthRotation::prepare: t1 < t0");
  const long k0 = static_cast<long>(std::floor(t0_s / step_s_)) - 1;
  const long k1 = static_cast<long>(std::floor(t1_s / step_s_)) + 2;
  std::vector<Vec9> nodes;
  nodes.reserve(static_cast<size_t>(k1 - k0 + 1));
  for (long k = k0; k <= k1; ++k) nodes.push_back(computeNode(k));
  prepared_k0_ = k0;
  prepared_ = std::move(nodes);
}

const Vec9& EarthRotation::node(long k) const {
  const long i = k - prepared_k0_;
  if (i >= 0 && i < static_cast<long>(prepared_.size())) return prepared_[static_cast<size_t>(i)];
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = lazy_.find(k);
  if (it == lazy_.end()) it = lazy_.emplace(k, computeNode(k)).first;
  return it->second;  // std::map nodes are stable: the reference outlives the lock
}

Eigen::Matrix3d EarthRotation::R_cirs_from_eci(double t_s) const {
  // 4-point Lagrange interpolation on nodes k-1, k, k+1, k+2 with u = (t - k h)/h in [0, 1).
  const double x = t_s / step_s_;
  const long k = static_cast<long>(std::floor(x));
  const double u = x - static_cast<double>(k);
  const double wm1 = -u * (u - 1.0) * (u - 2.0) / 6.0;
  const double w0 = (u + 1.0) * (u - 1.0) * (u - 2.0) / 2.0;
  const double w1 = -(u + 1.0) * u * (u - 2.0) / 2.0;
  const double w2 = (u + 1.0) * u * (u - 1.0) / 6.0;
  const Vec9 e = wm1 * node(k - 1) + w0 * node(k) + w1 * node(k + 1) + w2 * node(k + 2);
  Eigen::Matrix3d r;
  r << e(0), e(1), e(2), e(3), e(4), e(5), e(6), e(7), e(8);
  // One Newton step of the polar decomposition (Higham 1986): the interpolated matrix is
  // orthogonal to ~1e-15 already, the step makes it so to rounding.
  const Eigen::Matrix3d rtr = r.transpose() * r;
  r = 0.5 * r * (3.0 * Eigen::Matrix3d::Identity() - rtr);
  return r;
}

double EarthRotation::earthRotationAngle_rad(double t_s) const {
  const JulianDate2 ut1 = clock_.ut1Split(t_s);
  return eraEra00(ut1.jd1, ut1.jd2);
}

Eigen::Matrix3d EarthRotation::R_ecef_from_eci(double t_s) const {
  const MissionClock::TtUt1 ts = clock_.ttUt1(t_s);
  const Eigen::Matrix3d rc2i_e = R_cirs_from_eci(t_s);
  double rc2i[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) rc2i[i][j] = rc2i_e(i, j);
  const double era = earthRotationAngle_rad(t_s);  // precise split: smooth to 1e-15 rad
  const double sp = eraSp00(ts.tt.jd1, ts.tt.jd2);
  double rpom[3][3], rc2t[3][3];
  eraPom00(0.0, 0.0, sp, rpom);
  eraC2tcio(rc2i, era, rpom, rc2t);
  return fromErfa(rc2t);
}

Eigen::Matrix3d EarthRotation::R_ecef_from_eci_direct(double t_s) const {
  const MissionClock::TtUt1 ts = clock_.ttUt1(t_s);
  double rc2t[3][3];
  eraC2t06a(ts.tt.jd1, ts.tt.jd2, ts.ut1.jd1, ts.ut1.jd2, 0.0, 0.0, rc2t);
  return fromErfa(rc2t);
}

Eigen::Vector3d earthPoleEci(const JulianDate2& tt) {
  double rc2i[3][3];
  eraC2i06a(tt.jd1, tt.jd2, rc2i);
  return Eigen::Vector3d(rc2i[2][0], rc2i[2][1], rc2i[2][2]).normalized();
}

}  // namespace vizir
