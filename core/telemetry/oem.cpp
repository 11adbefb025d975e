#include "core/telemetry/oem.hpp"

#include <cmath>
#include <cstdio>
#include <memory>
#include <set>

#include "core/frames/celestial_frames.hpp"
#include "core/frames/eci_ecef.hpp"
#include "core/telemetry/ccsds_xml.hpp"
#include "core/time/time_scales.hpp"

namespace vizir {
namespace {

const std::set<std::string> kMetaKeys = {
    "OBJECT_NAME", "OBJECT_ID", "CENTER_NAME", "REF_FRAME", "REF_FRAME_EPOCH", "TIME_SYSTEM",
    "START_TIME", "USEABLE_START_TIME", "USEABLE_STOP_TIME", "STOP_TIME", "INTERPOLATION",
    "INTERPOLATION_DEGREE"};
const char* const kMandatory[] = {"OBJECT_NAME", "OBJECT_ID", "CENTER_NAME", "REF_FRAME",
                                  "TIME_SYSTEM", "START_TIME", "STOP_TIME"};

std::string g17(double x) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", x);
  return b;
}

/// One segment's frame: the celestial frame, frozen at REF_FRAME_EPOCH for MOD/TOD/TEME.
struct SegmentFrame {
  CelestialFrame frame = CelestialFrame::Gcrf;
  std::optional<TaiInstant> frozen_at;
  std::unique_ptr<FrameOfDate> of_date;  ///< built at the first sample (the time base is known)
};

CelestialFrame frameOf(const std::string& path, const CcsdsField& f, bool allow_local_orbital, bool* local) {
  if (const auto c = celestialFrameNamed(f.value)) return *c;
  const std::string u = upper(f.value);
  if (allow_local_orbital && (u == "RTN" || u == "RIC" || u == "RSW")) {
    *local = true;
    return CelestialFrame::Gcrf;
  }
  kvnError(path, f.line, f.key + " = " + f.value + ": unsupported frame (GCRF, ICRF, EME2000, J2000, MOD, TOD, TEME, ITRF" +
                             std::string(allow_local_orbital ? ", RTN" : "") + ")", DiagnosticCode::UnknownName);
}

/// R_gcrf_from_frame at t_s, and (for ITRF) the Earth's angular velocity block of the state
/// Jacobian: d(r_eci, v_eci) / d(r_f, v_f).
Eigen::Matrix<double, 6, 6> stateJacobian(SegmentFrame& sf, double t_s, double frozen_t_s) {
  const bool frozen = sf.frozen_at.has_value();
  const Eigen::Matrix3d Rt = sf.of_date->R_frame_from_gcrf(frozen ? frozen_t_s : t_s).transpose();
  Eigen::Matrix<double, 6, 6> J = Eigen::Matrix<double, 6, 6>::Zero();
  J.topLeftCorner<3, 3>() = Rt;
  J.bottomRightCorner<3, 3>() = Rt;
  if (sf.frame == CelestialFrame::Itrf) {  // v_eci = Rt (v_ecef + w x r_ecef)
    const Eigen::Vector3d w = earthAngularVelocityEcef_rad_s();
    Eigen::Matrix3d W;
    W << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
    J.bottomLeftCorner<3, 3>() = Rt * W;
  }
  return J;
}

void readCovariance(const CcsdsMessage& m, const CcsdsCovarianceBlock& b, TimeSystem scale, SegmentFrame& seg_frame,
                    CcsdsTimeBase& time, const JulianDate2& epoch_utc, const Telemetry& tm, size_t first_sample,
                    double frozen_t_s, Telemetry& out) {
  const CcsdsField* epoch = findField(b.keys, "EPOCH");
  if (!epoch) kvnError(m.path, b.line, "EPOCH missing in the covariance block", DiagnosticCode::MissingKey);
  TelemetryCovariance c;
  c.line = epoch->line;
  c.t_s = time.seconds(kvnInstant(m.path, epoch->line, epoch->value, scale));
  // The lower triangle, row i with i + 1 numbers, in km^2, km^2/s, km^2/s^2 -> SI (x 1e6).
  if (b.rows.size() != 6)
    kvnError(m.path, b.rows.empty() ? epoch->line : b.rows.back().line,
             "covariance matrix of " + std::to_string(b.rows.size()) + " row(s): a 6x6 lower triangle (6 rows) expected", DiagnosticCode::WrongType);
  Eigen::Matrix<double, 6, 6> P;
  for (size_t i = 0; i < 6; ++i) {
    const CcsdsRow& r = b.rows[i];
    if (r.words.size() != i + 1)
      kvnError(m.path, r.line, "covariance row " + std::to_string(i + 1) + " has " + std::to_string(r.words.size()) +
                                   " number(s), " + std::to_string(i + 1) + " expected (lower triangle)", DiagnosticCode::WrongType);
    static const char* const kAxes[] = {"X", "Y", "Z", "X_DOT", "Y_DOT", "Z_DOT"};
    for (size_t j = 0; j <= i; ++j)
      P(i, j) = P(j, i) = kvnNumber(m.path, r.line, std::string("C") + kAxes[i] + "_" + kAxes[j], r.words[j]) * 1e6;
  }
  const CcsdsField* cf = findField(b.keys, "COV_REF_FRAME");
  Eigen::Matrix<double, 6, 6> J;
  if (cf) {
    bool local = false;
    SegmentFrame own;
    own.frame = frameOf(m.path, *cf, true, &local);
    if (local) {  // RTN: R along r, N along r x v, T = N x R, from the state at that epoch
      const TelemetrySample* s = nullptr;
      for (size_t k = first_sample; k < tm.samples.size(); ++k)
        if (std::abs(tm.samples[k].t_s - c.t_s) < 1e-3) s = &tm.samples[k];
      if (!s) kvnError(m.path, cf->line, "COV_REF_FRAME = " + cf->value + ": no state at the covariance's EPOCH to orient it");
      const Eigen::Vector3d R = s->r_eci_m.normalized(), N = s->r_eci_m.cross(s->v_eci_m_s).normalized();
      Eigen::Matrix3d M;
      M.col(0) = R;
      M.col(1) = N.cross(R);
      M.col(2) = N;
      J.setZero();
      J.topLeftCorner<3, 3>() = M;
      J.bottomRightCorner<3, 3>() = M;
    } else {
      own.of_date = std::make_unique<FrameOfDate>(own.frame, epoch_utc);
      J = stateJacobian(own, c.t_s, c.t_s);
    }
  } else {
    J = stateJacobian(seg_frame, c.t_s, frozen_t_s);
  }
  c.P_eci = J * P * J.transpose();
  if (!c.P_eci.allFinite()) kvnError(m.path, b.line, "covariance matrix: not finite");
  out.covariances.push_back(c);
}

}  // namespace

Telemetry readOem(const std::string& path, const CcsdsReadOptions& options) {
  return oemTelemetry(ccsdsMessage(path, readTextFile(path), "OEM"), options);
}

Telemetry oemTelemetry(const CcsdsMessage& m, const CcsdsReadOptions& options) {
  checkMessageHeader(m);
  Telemetry tm;
  tm.source = m.path;
  CcsdsTimeBase time(options);
  std::optional<CcsdsField> first_ts;
  for (const CcsdsSegment& seg : m.segments) {
    if (const CcsdsField* c = findField(seg.meta, "CENTER_NAME"))  // first: the reason a Mars file is refused
      checkCenter(m.path, KvnLine{c->line, "", c->key, c->value}, options);
    for (const CcsdsField& f : seg.meta)
      if (!kMetaKeys.count(f.key)) kvnError(m.path, f.line, f.key + ": unknown OEM metadata keyword", DiagnosticCode::UnknownKey);
    for (const char* k : kMandatory) requireMeta(m, seg, k);
    const TimeSystem scale = segmentTimeSystem(m, seg, first_ts);
    for (const char* k : {"START_TIME", "STOP_TIME", "USEABLE_START_TIME", "USEABLE_STOP_TIME"})
      if (const CcsdsField* f = findField(seg.meta, k)) kvnInstant(m.path, f->line, f->value, scale);
    bool local = false;
    SegmentFrame sf;
    sf.frame = frameOf(m.path, requireMeta(m, seg, "REF_FRAME"), false, &local);
    const bool of_date = sf.frame == CelestialFrame::Mod || sf.frame == CelestialFrame::Tod || sf.frame == CelestialFrame::Teme;
    if (const CcsdsField* e = findField(seg.meta, "REF_FRAME_EPOCH")) {
      const TaiInstant at = kvnInstant(m.path, e->line, e->value, scale);
      if (of_date) sf.frozen_at = at;  // other frames' epochs are intrinsic (ODM 502.0-B-2 table 5-3)
    }
    double frozen_t_s = 0.0;
    const size_t first_sample = tm.samples.size();
    for (const CcsdsRow& row : seg.data) {
      const std::vector<std::string>& w = row.words;
      if (w.size() != 7 && w.size() != 10)
        kvnError(m.path, row.line, "a state line needs an epoch and 6 (or 9) numbers, got " + std::to_string(w.size() - 1), DiagnosticCode::WrongType);
      TelemetrySample s;
      s.t_s = time.seconds(kvnInstant(m.path, row.line, w[0], scale));
      double x[9];
      static const char* const kColumns[] = {"X", "Y", "Z", "X_DOT", "Y_DOT", "Z_DOT", "X_DDOT", "Y_DDOT", "Z_DDOT"};
      for (size_t k = 1; k < w.size(); ++k) x[k - 1] = kvnNumber(m.path, row.line, kColumns[k - 1], w[k]) * 1000.0;
      if (!sf.of_date) {
        sf.of_date = std::make_unique<FrameOfDate>(sf.frame, *time.epochUtc());
        if (sf.frozen_at) frozen_t_s = time.seconds(*sf.frozen_at);
      }
      s.line = row.line;
      s.has_position = s.has_velocity = true;
      const Eigen::Vector3d r(x[0], x[1], x[2]), v(x[3], x[4], x[5]);
      if (sf.frame == CelestialFrame::Itrf) {
        const Eigen::Matrix3d R = sf.of_date->R_frame_from_gcrf(s.t_s);
        const StateEci e = ecefToEci(StateEcef{r, v, Eigen::Vector3d::Zero()}, R);
        s.r_eci_m = e.r_m;
        s.v_eci_m_s = e.v_m_s;
      } else {
        const StateEci e = stateToGcrf(*sf.of_date, sf.frozen_at ? frozen_t_s : s.t_s, r, v, sf.frozen_at.has_value());
        s.r_eci_m = e.r_m;
        s.v_eci_m_s = e.v_m_s;
      }
      tm.samples.push_back(s);
    }
    if (seg.data.empty()) kvnError(m.path, seg.line, "the segment has no state lines", DiagnosticCode::Syntax);
    for (const CcsdsCovarianceBlock& b : seg.covariance)
      readCovariance(m, b, scale, sf, time, *time.epochUtc(), tm, first_sample, frozen_t_s, tm);
  }
  if (tm.samples.empty()) kvnError(m.path, m.last_line, "no state lines", DiagnosticCode::Syntax);
  tm.epoch_utc = options.epoch_utc ? options.epoch_utc : time.epochUtc();
  return tm;
}

std::string oemText(const std::vector<OemState>& states, const JulianDate2& epoch_utc,
                    const std::string& object_name) {
  const TaiInstant epoch = instantOfUtc(epoch_utc).value_or(TaiInstant{});
  const auto text = [&](double t_s) { return formatCcsdsEpochUtc(addSeconds(epoch, t_s)); };
  std::string out = "CCSDS_OEM_VERS = 2.0\nCREATION_DATE = " + formatCcsdsEpochUtc(epoch_utc) +
                    "\nORIGINATOR = VIZIR\n\nMETA_START\nOBJECT_NAME = " + object_name +
                    "\nOBJECT_ID = " + object_name +
                    "\nCENTER_NAME = EARTH\nREF_FRAME = GCRF\nTIME_SYSTEM = UTC\n";
  if (!states.empty()) {
    out += "START_TIME = " + text(states.front().t_s) + "\n";
    out += "STOP_TIME = " + text(states.back().t_s) + "\n";
  }
  out += "META_STOP\n\nCOMMENT positions km, velocities km/s, ECI = GCRF (doc/formats.md)\n";
  for (const OemState& s : states) {
    out += text(s.t_s);
    for (int k = 0; k < 3; ++k) out += " " + g17(s.state.r_m[k] / 1000.0);
    for (int k = 0; k < 3; ++k) out += " " + g17(s.state.v_m_s[k] / 1000.0);
    out += "\n";
  }
  return out;
}

}  // namespace vizir
