#include "core/telemetry/aem.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <set>

#include "core/frames/celestial_frames.hpp"
#include "core/math/angles.hpp"
#include "core/telemetry/ccsds_xml.hpp"
#include "core/time/time_scales.hpp"

namespace vizir {
namespace {

std::string g17(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

const std::set<std::string> kMetaKeys = {
    "OBJECT_NAME", "OBJECT_ID", "CENTER_NAME", "REF_FRAME_A", "REF_FRAME_B", "ATTITUDE_DIR",
    "TIME_SYSTEM", "START_TIME", "USEABLE_START_TIME", "USEABLE_STOP_TIME", "STOP_TIME",
    "ATTITUDE_TYPE", "QUATERNION_TYPE", "EULER_ROT_SEQ", "RATE_FRAME", "ANGVEL_FRAME",
    "INTERPOLATION_METHOD", "INTERPOLATION_DEGREE"};
/// Keywords of one version only (ADM 504.0-B-1 table 4-3, 504.0-B-2 table 4-3).
const std::set<std::string> kOnlyV1 = {"ATTITUDE_DIR", "RATE_FRAME"};
const std::set<std::string> kOnlyV2 = {"ANGVEL_FRAME"};

enum class Kind { Quaternion, Euler, Spin };
struct AttitudeType {
  const char* name;
  size_t columns;
  Kind kind;
};
const AttitudeType kTypes[] = {
    {"QUATERNION", 4, Kind::Quaternion},       {"QUATERNION_DERIVATIVE", 8, Kind::Quaternion},
    {"QUATERNION_RATE", 7, Kind::Quaternion},  {"QUATERNION_ANGVEL", 7, Kind::Quaternion},
    {"EULER_ANGLE", 3, Kind::Euler},           {"EULER_ANGLE_RATE", 6, Kind::Euler},
    {"EULER_ANGLE_DERIVATIVE", 6, Kind::Euler}, {"EULER_ANGLE_ANGVEL", 6, Kind::Euler},
    {"SPIN", 4, Kind::Spin},                   {"SPIN_NUTATION", 7, Kind::Spin},
    {"SPIN_NUTATION_MOM", 7, Kind::Spin}};

/// "EULER ANGLE/RATE" -> "EULER_ANGLE_RATE": separators [ _/]+ are one (as Orekit reads them).
std::string normalType(const std::string& v) {
  std::string out;
  for (char c : upper(v)) {
    const bool sep = c == ' ' || c == '_' || c == '/';
    if (sep) {
      if (!out.empty() && out.back() != '_') out += '_';
    } else {
      out += c;
    }
  }
  return out;
}

/// "ZXZ", "312" -> axis indices; nullopt unless three axes with no two neighbours the same.
std::optional<std::array<int, 3>> rotationSequence(const std::string& v) {
  const std::string u = upper(v);
  if (u.size() != 3) return std::nullopt;
  std::array<int, 3> axes{};
  for (int i = 0; i < 3; ++i) {
    const char c = u[static_cast<size_t>(i)];
    if (c >= 'X' && c <= 'Z') axes[static_cast<size_t>(i)] = c - 'X';
    else if (c >= '1' && c <= '3') axes[static_cast<size_t>(i)] = c - '1';
    else return std::nullopt;
  }
  if (axes[0] == axes[1] || axes[1] == axes[2]) return std::nullopt;
  return axes;
}

/// q_Y_from_X of the Euler sequence: the axes turned by a1 about axis 1, then a2, then a3.
Eigen::Quaterniond eulerFrameTransform(const std::array<int, 3>& axes, const double a_rad[3]) {
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  for (int i = 0; i < 3; ++i)
    q = Eigen::Quaterniond(Eigen::AngleAxisd(-a_rad[i], Eigen::Vector3d::Unit(axes[static_cast<size_t>(i)]))) * q;
  return q;
}

/// The blue book's name of data column k (0 = the first number after the epoch).
std::string columnName(const AttitudeType& t, bool scalar_first, size_t k) {
  static const char* const kQ[] = {"Q1", "Q2", "Q3"};
  static const char* const kEuler[] = {"ANGLE_1", "ANGLE_2", "ANGLE_3", "RATE_1", "RATE_2", "RATE_3"};
  static const char* const kSpin[] = {"SPIN_ALPHA", "SPIN_DELTA", "SPIN_ANGLE", "SPIN_ANGLE_VEL", "NUTATION", "NUTATION_PER",
                                      "NUTATION_PHASE"};
  if (t.kind == Kind::Euler) return kEuler[k];
  if (t.kind == Kind::Spin) return kSpin[k];
  const size_t q = k % 4;
  const std::string name = scalar_first ? (q == 0 ? "QC" : kQ[q - 1]) : (q == 3 ? "QC" : kQ[q]);
  if (k < 4) return name;
  return std::string(t.name) == "QUATERNION_DERIVATIVE" ? name + "_DOT" : std::string("RATE_") + std::to_string(k - 3);
}

struct SegmentMeta {
  const AttitudeType* type = nullptr;
  TimeSystem scale = TimeSystem::Utc;
  bool a2b = true, scalar_first = true, body_is_b = true;
  std::array<int, 3> axes{};
  CelestialFrame external = CelestialFrame::Gcrf;
  TelemetryAttitudeFrame body;
};

CelestialFrame externalFrame(const std::string& path, const CcsdsField& f) {
  if (const auto c = celestialFrameNamed(f.value)) return *c;
  const std::string u = upper(f.value);
  for (const char* lof : {"LVLH", "RTN", "RIC", "RSW", "TNW", "QSW", "NTW", "VNC", "VVLH", "EQW", "LVLH_ROTATING", "LVLH_INERTIAL"})
    if (u == lof)
      kvnError(path, f.line, f.key + " = " + f.value +
                                 ": an orbit-relative frame (its axes follow the orbit, which an AEM does not carry): not supported", DiagnosticCode::UnknownName);
  kvnError(path, f.line, f.key + " = " + f.value +
                             ": unsupported frame (GCRF, ICRF, EME2000, J2000, MOD, TOD, TEME, GTOD, ITRF, or a spacecraft frame)", DiagnosticCode::UnknownName);
}

SegmentMeta segmentMeta(const CcsdsMessage& m, const CcsdsSegment& seg, bool v2, const CcsdsReadOptions& o,
                        std::optional<CcsdsField>& first_ts) {
  if (const CcsdsField* c = findField(seg.meta, "CENTER_NAME"))  // first: the reason a Mars file is refused
    checkCenter(m.path, KvnLine{c->line, "", c->key, c->value}, o);
  for (const CcsdsField& f : seg.meta) {
    if (!kMetaKeys.count(f.key)) kvnError(m.path, f.line, f.key + ": unknown AEM metadata keyword", DiagnosticCode::UnknownKey);
    if (v2 && kOnlyV1.count(f.key))
      kvnError(m.path, f.line, f.key + ": not a keyword of ADM version 2 (CCSDS_AEM_VERS = " + m.version.value +
                                   (f.key == "ATTITUDE_DIR" ? "; version 2 data always rotate REF_FRAME_A into REF_FRAME_B)"
                                                            : "; version 2 names ANGVEL_FRAME)"), DiagnosticCode::UnknownKey);
    if (!v2 && kOnlyV2.count(f.key))
      kvnError(m.path, f.line, f.key + ": not a keyword of ADM version 1 (CCSDS_AEM_VERS = " + m.version.value + ")", DiagnosticCode::UnknownKey);
  }
  for (const char* k : {"OBJECT_NAME", "OBJECT_ID", "REF_FRAME_A", "REF_FRAME_B", "START_TIME", "STOP_TIME"})
    requireMeta(m, seg, k);
  SegmentMeta s;
  s.scale = segmentTimeSystem(m, seg, first_ts);
  for (const char* k : {"START_TIME", "STOP_TIME", "USEABLE_START_TIME", "USEABLE_STOP_TIME"})
    if (const CcsdsField* f = findField(seg.meta, k)) kvnInstant(m.path, f->line, f->value, s.scale);
  // Frames: one spacecraft frame, one celestial.
  const CcsdsField& fa = requireMeta(m, seg, "REF_FRAME_A");
  const CcsdsField& fb = requireMeta(m, seg, "REF_FRAME_B");
  const bool a_body = classifyFrame(fa.value) == FrameClass::Body, b_body = classifyFrame(fb.value) == FrameClass::Body;
  if (a_body == b_body) {
    if (a_body)
      kvnError(m.path, fb.line, "REF_FRAME_B = " + fb.value + ": both frames are spacecraft frames (REF_FRAME_A = " +
                                    fa.value + "); one must be celestial (EME2000, GCRF, ITRF, ...)", DiagnosticCode::UnknownName);
    externalFrame(m.path, fa);  // refuses an unsupported or orbit-relative frame by name
    externalFrame(m.path, fb);
    kvnError(m.path, fb.line, "REF_FRAME_B = " + fb.value + ": neither frame is a spacecraft frame (REF_FRAME_A = " +
                                  fa.value + "); one must be (SC_BODY_n, INSTRUMENT_n, ...)", DiagnosticCode::UnknownName);
  }
  s.body_is_b = b_body;
  const CcsdsField& body = b_body ? fb : fa;
  s.external = externalFrame(m.path, b_body ? fa : fb);
  s.body = {m.path, body.key, body.value, body.line};
  // Direction.
  if (!v2) {
    const CcsdsField& d = requireMeta(m, seg, "ATTITUDE_DIR");
    const std::string v = upper(d.value);
    if (v != "A2B" && v != "B2A") kvnError(m.path, d.line, "ATTITUDE_DIR = " + d.value + ": A2B or B2A expected", DiagnosticCode::UnknownName);
    s.a2b = v == "A2B";
  }
  // Type and its layout.
  const CcsdsField& t = requireMeta(m, seg, "ATTITUDE_TYPE");
  for (const AttitudeType& at : kTypes)
    if (normalType(t.value) == at.name) s.type = &at;
  if (!s.type)
    kvnError(m.path, t.line, "ATTITUDE_TYPE = " + t.value + ": unsupported attitude type (QUATERNION[/DERIVATIVE|/RATE|/ANGVEL], "
                                                            "EULER_ANGLE[/RATE|/DERIVATIVE|/ANGVEL], SPIN[/NUTATION|/NUTATION_MOM])", DiagnosticCode::UnknownName);
  const CcsdsField* qt = findField(seg.meta, "QUATERNION_TYPE");
  if (qt) {
    const std::string v = upper(qt->value);
    if (v != "FIRST" && v != "LAST") kvnError(m.path, qt->line, "QUATERNION_TYPE = " + qt->value + ": FIRST or LAST expected", DiagnosticCode::UnknownName);
    if (v2 && v == "FIRST")
      kvnError(m.path, qt->line, "QUATERNION_TYPE = FIRST: ADM version 2 puts the scalar last (QC after Q1 Q2 Q3); "
                                 "FIRST belongs to version 1");
    s.scalar_first = v == "FIRST";
  } else if (v2) {
    s.scalar_first = false;
  } else if (s.type->kind == Kind::Quaternion && std::string(s.type->name) == "QUATERNION_RATE") {
    s.scalar_first = false;  // optional for this type in v1; unset it means LAST (as Orekit reads it)
  } else if (s.type->kind == Kind::Quaternion && !seg.named_quaternion) {
    kvnError(m.path, t.line, "QUATERNION_TYPE missing in the metadata (ADM version 1 needs it for ATTITUDE_TYPE = " +
                                 t.value + ")", DiagnosticCode::MissingKey);
  }
  if (seg.named_quaternion) s.scalar_first = true;  // XML: put scalar first by name
  if (s.type->kind == Kind::Euler) {
    const CcsdsField& r = requireMeta(m, seg, "EULER_ROT_SEQ");
    const auto axes = rotationSequence(r.value);
    if (!axes)
      kvnError(m.path, r.line, "EULER_ROT_SEQ = " + r.value +
                                   ": not a rotation sequence (three of X, Y, Z or 1, 2, 3, no axis twice in a row)", DiagnosticCode::UnknownName);
    s.axes = *axes;
  }
  return s;
}

}  // namespace

Telemetry readAem(const std::string& path, const CcsdsReadOptions& options) {
  return aemTelemetry(ccsdsMessage(path, readTextFile(path), "AEM"), options);
}

Telemetry aemTelemetry(const CcsdsMessage& m, const CcsdsReadOptions& options) {
  checkMessageHeader(m);
  const bool v2 = kvnNumber(m.path, m.version.line, m.version.value) >= 2.0;
  Telemetry tm;
  tm.source = m.path;
  CcsdsTimeBase time(options);
  std::optional<CcsdsField> first_ts;
  for (const CcsdsSegment& seg : m.segments) {
    const SegmentMeta meta = segmentMeta(m, seg, v2, options, first_ts);
    tm.attitude_frames.push_back(meta.body);
    const int frame_index = static_cast<int>(tm.attitude_frames.size()) - 1;
    std::unique_ptr<FrameOfDate> external;
    for (const CcsdsRow& row : seg.data) {
      const std::vector<std::string>& w = row.words;
      if (w.size() != meta.type->columns + 1)
        kvnError(m.path, row.line, "expected an epoch and " + std::to_string(meta.type->columns) + " numbers (ATTITUDE_TYPE " +
                                       meta.type->name + "), got " + std::to_string(w.size() - 1), DiagnosticCode::WrongType);
      TelemetrySample s;
      s.t_s = time.seconds(kvnInstant(m.path, row.line, w[0], meta.scale));
      double x[8] = {0, 0, 0, 0, 0, 0, 0, 0};
      for (size_t k = 1; k < w.size(); ++k) x[k - 1] = kvnNumber(m.path, row.line, columnName(*meta.type, meta.scalar_first, k - 1), w[k]);
      // The rotation the data give, first frame -> second frame as q_second_from_first.
      Eigen::Quaterniond q;
      if (meta.type->kind == Kind::Quaternion) {
        const Eigen::Quaterniond Q = meta.scalar_first ? Eigen::Quaterniond(x[0], x[1], x[2], x[3])
                                                       : Eigen::Quaterniond(x[3], x[0], x[1], x[2]);
        q = Q.conjugate();  // not normalised here: the cleaning step reports it
      } else if (meta.type->kind == Kind::Euler) {
        const double a[3] = {x[0] * kDegToRad, x[1] * kDegToRad, x[2] * kDegToRad};
        q = eulerFrameTransform(meta.axes, a);
      } else {
        const double a[3] = {(x[0] + 90.0) * kDegToRad, (90.0 - x[1]) * kDegToRad, x[2] * kDegToRad};
        q = eulerFrameTransform({2, 0, 2}, a);
      }
      const Eigen::Quaterniond q_b_from_a = meta.a2b ? q : q.conjugate();
      const Eigen::Quaterniond q_body_from_ref = meta.body_is_b ? q_b_from_a : q_b_from_a.conjugate();
      if (!external) external = std::make_unique<FrameOfDate>(meta.external, *time.epochUtc());
      s.line = row.line;
      s.has_attitude = true;
      s.q_body_from_eci = meta.external == CelestialFrame::Gcrf
                              ? q_body_from_ref
                              : q_body_from_ref * Eigen::Quaterniond(external->R_frame_from_gcrf(s.t_s));
      s.attitude_frame = frame_index;
      tm.samples.push_back(s);
    }
    if (seg.data.empty()) kvnError(m.path, seg.line, "the segment has no attitude lines", DiagnosticCode::Syntax);
  }
  if (tm.samples.empty()) kvnError(m.path, m.last_line, "no attitude lines", DiagnosticCode::Syntax);
  tm.epoch_utc = options.epoch_utc ? options.epoch_utc : time.epochUtc();
  return tm;
}

std::string aemText(const std::vector<std::vector<AemAttitude>>& segments,
                    const JulianDate2& epoch_utc, const std::string& object_name,
                    const std::string& body_frame, const std::string& comment) {
  const TaiInstant epoch = instantOfUtc(epoch_utc).value_or(TaiInstant{});
  const auto text = [&](double t_s) { return formatCcsdsEpochUtc(addSeconds(epoch, t_s)); };
  std::string out = "CCSDS_AEM_VERS = 1.0\nCREATION_DATE = " + formatCcsdsEpochUtc(epoch_utc) +
                    "\nORIGINATOR = VIZIR\n";
  for (const std::vector<AemAttitude>& attitudes : segments) {
    if (attitudes.empty()) continue;
    out += "\nMETA_START\n";
    if (!comment.empty()) out += "COMMENT " + comment + "\n";
    out += "OBJECT_NAME = " + object_name + "\nOBJECT_ID = " + object_name +
           "\nCENTER_NAME = EARTH\nREF_FRAME_A = GCRF\nREF_FRAME_B = " + body_frame +
           "\nATTITUDE_DIR = A2B\nTIME_SYSTEM = UTC\n";
    out += "START_TIME = " + text(attitudes.front().t_s) + "\n";
    out += "STOP_TIME = " + text(attitudes.back().t_s) + "\n";
    out += "ATTITUDE_TYPE = QUATERNION\nQUATERNION_TYPE = FIRST\nMETA_STOP\n\nDATA_START\n";
    for (const AemAttitude& a : attitudes) {
      const Eigen::Quaterniond Q = a.q_frame_from_eci.conjugate();  // the A2B rotation (header)
      out += text(a.t_s) + " " + g17(Q.w()) + " " + g17(Q.x()) + " " +
             g17(Q.y()) + " " + g17(Q.z()) + "\n";
    }
    out += "DATA_STOP\n";
  }
  return out;
}

}  // namespace vizir
