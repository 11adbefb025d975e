#include "core/frames/celestial_frames.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include <Eigen/Geometry>
#include <erfa.h>

#include "core/frames/earth_rotation.hpp"

namespace vizir {
namespace {

Eigen::Matrix3d fromErfa(const double r[3][3]) {
  Eigen::Matrix3d m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = r[i][j];
  return m;
}

}  // namespace

std::optional<CelestialFrame> celestialFrameNamed(const std::string& name) {
  std::string u = name;
  std::transform(u.begin(), u.end(), u.begin(), [](unsigned char c) { return std::toupper(c); });
  if (u == "GCRF" || u == "ICRF") return CelestialFrame::Gcrf;
  if (u == "EME2000" || u == "J2000") return CelestialFrame::Eme2000;
  if (u == "MOD") return CelestialFrame::Mod;
  if (u == "TOD") return CelestialFrame::Tod;
  if (u == "TEME") return CelestialFrame::Teme;
  if (u == "GTOD") return CelestialFrame::Gtod;
  if (u.rfind("ITRF", 0) == 0) return CelestialFrame::Itrf;
  return std::nullopt;
}

bool earthFixed(CelestialFrame f) { return f == CelestialFrame::Itrf || f == CelestialFrame::Gtod; }

Eigen::Matrix3d R_frame_from_gcrf(CelestialFrame f, const JulianDate2& tt, const JulianDate2& ut1) {
  double r[3][3], rb[3][3], rp[3][3], rbp[3][3];
  switch (f) {
    case CelestialFrame::Gcrf:
      return Eigen::Matrix3d::Identity();
    case CelestialFrame::Eme2000:
      eraBp06(tt.jd1, tt.jd2, rb, rp, rbp);
      return fromErfa(rb);
    case CelestialFrame::Mod:
      eraBp06(tt.jd1, tt.jd2, rb, rp, rbp);
      return fromErfa(rbp);
    case CelestialFrame::Tod:
      eraPnm06a(tt.jd1, tt.jd2, r);
      return fromErfa(r);
    case CelestialFrame::Teme:
      eraPnm06a(tt.jd1, tt.jd2, r);
      eraRz(eraEe06a(tt.jd1, tt.jd2), r);  // r = R3(EqE) r
      return fromErfa(r);
    case CelestialFrame::Gtod:
      eraPnm06a(tt.jd1, tt.jd2, r);
      eraRz(eraGst06a(ut1.jd1, ut1.jd2, tt.jd1, tt.jd2), r);
      return fromErfa(r);
    case CelestialFrame::Itrf: {
      eraC2t06a(tt.jd1, tt.jd2, ut1.jd1, ut1.jd2, 0.0, 0.0, r);
      return fromErfa(r);
    }
  }
  return Eigen::Matrix3d::Identity();
}

Eigen::Matrix3d R_frame_from_gcrf(CelestialFrame f, const MissionClock& clock, double t_s) {
  if (f == CelestialFrame::Gcrf) return Eigen::Matrix3d::Identity();
  const MissionClock::TtUt1 tu = clock.ttUt1(t_s);
  return R_frame_from_gcrf(f, tu.tt, tu.ut1);
}

namespace {
constexpr double kNodeStep_s = 600.0;
}

FrameOfDate::FrameOfDate(CelestialFrame f, const JulianDate2& epoch_utc) : frame_(f), clock_(epoch_utc) {
  if (f == CelestialFrame::Itrf) earth_ = std::make_shared<EarthRotation>(clock_);
  if (f == CelestialFrame::Eme2000) constant_ = vizir::R_frame_from_gcrf(f, clock_, 0.0);
}

const FrameOfDate::Node& FrameOfDate::node(long k) {
  auto it = nodes_.find(k);
  if (it != nodes_.end()) return it->second;
  const double t = k * kNodeStep_s;
  const CelestialFrame pn = frame_ == CelestialFrame::Gtod ? CelestialFrame::Tod : frame_;
  Node n{vizir::R_frame_from_gcrf(pn, clock_, t), 0.0};
  if (frame_ == CelestialFrame::Gtod) {
    const JulianDate2 tt = clock_.tt(t);
    n.ee = eraEe06a(tt.jd1, tt.jd2);
  }
  return nodes_.emplace(k, n).first->second;
}

Eigen::Matrix3d FrameOfDate::R_frame_from_gcrf(double t_s) {
  switch (frame_) {
    case CelestialFrame::Gcrf:
    case CelestialFrame::Eme2000:
      return constant_;
    case CelestialFrame::Itrf:
      return earth_->R_ecef_from_eci(t_s);
    default:
      break;
  }
  const long k = static_cast<long>(std::floor(t_s / kNodeStep_s));
  const double u = t_s / kNodeStep_s - static_cast<double>(k);
  const Node& a = node(k);
  const Node& b = node(k + 1);
  Eigen::Matrix3d R = (1.0 - u) * a.R + u * b.R;
  if (frame_ != CelestialFrame::Gtod) return R;
  const MissionClock::TtUt1 tu = clock_.ttUt1(t_s);
  const double gst = eraGmst06(tu.ut1.jd1, tu.ut1.jd2, tu.tt.jd1, tu.tt.jd2) + (1.0 - u) * a.ee + u * b.ee;
  return Eigen::AngleAxisd(-gst, Eigen::Vector3d::UnitZ()).toRotationMatrix() * R;  // R3(gst) R
}

StateEci stateToGcrf(FrameOfDate& frame, double t_of_date_s, const Eigen::Vector3d& r_f,
                     const Eigen::Vector3d& v_f, bool frozen) {
  const Eigen::Matrix3d Rt = frame.R_frame_from_gcrf(t_of_date_s).transpose();
  StateEci s;
  s.r_m = Rt * r_f;
  s.v_m_s = Rt * v_f;
  if (!frozen && frame.frame() != CelestialFrame::Gcrf && frame.frame() != CelestialFrame::Eme2000) {
    const Eigen::Matrix3d dRt =
        (frame.R_frame_from_gcrf(t_of_date_s + 1.0) - frame.R_frame_from_gcrf(t_of_date_s - 1.0)).transpose() / 2.0;
    s.v_m_s += dRt * r_f;
  }
  return s;
}

}  // namespace vizir
