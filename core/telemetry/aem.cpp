#include "core/telemetry/aem.hpp"

#include <cstdio>
#include <memory>
#include <set>

#include "core/frames/earth_rotation.hpp"
#include "core/time/time_scales.hpp"

namespace vizir {
namespace {

const std::set<std::string> kHeaderKeys = {"CREATION_DATE", "ORIGINATOR", "CLASSIFICATION",
                                           "MESSAGE_ID"};
const std::set<std::string> kMetaKeys = {
    "OBJECT_NAME", "OBJECT_ID", "CENTER_NAME", "REF_FRAME_A", "REF_FRAME_B", "ATTITUDE_DIR",
    "TIME_SYSTEM", "START_TIME", "USEABLE_START_TIME", "USEABLE_STOP_TIME", "STOP_TIME",
    "ATTITUDE_TYPE", "QUATERNION_TYPE", "EULER_ROT_SEQ", "RATE_FRAME", "INTERPOLATION_METHOD",
    "INTERPOLATION_DEGREE"};

struct AemMeta {
  TimeSystem scale = TimeSystem::Utc;
  FrameClass a = FrameClass::Unsupported, b = FrameClass::Unsupported;
  bool a2b = true, scalar_first = true, have_qtype = false;
  size_t columns = 4;
  int frames_line = 0;
  TelemetryAttitudeFrame body;  ///< the body frame's keyword, name and line
};

std::string g17(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

void metaKey(const std::string& path, const KvnLine& l, const CcsdsReadOptions& o, AemMeta& m) {
  if (!kMetaKeys.count(l.key)) kvnError(path, l.number, l.key + ": unknown AEM metadata keyword");
  const std::string v = upper(l.value);
  if (l.key == "CENTER_NAME") checkCenter(path, l, o);
  if (l.key == "TIME_SYSTEM") m.scale = checkTimeSystem(path, l);
  if (l.key == "REF_FRAME_A" || l.key == "REF_FRAME_B") {
    const FrameClass c = classifyFrame(v);
    if (c == FrameClass::Unsupported)
      kvnError(path, l.number, l.key + " = " + l.value + ": unsupported frame");
    (l.key == "REF_FRAME_A" ? m.a : m.b) = c;
    m.frames_line = l.number;
    if (c == FrameClass::Body) m.body = {path, l.key, l.value, l.number};
  }
  if (l.key == "ATTITUDE_DIR") {
    if (v != "A2B" && v != "B2A") kvnError(path, l.number, "ATTITUDE_DIR = " + l.value + ": A2B or B2A expected");
    m.a2b = v == "A2B";
  }
  if (l.key == "QUATERNION_TYPE") {
    if (v != "FIRST" && v != "LAST") kvnError(path, l.number, "QUATERNION_TYPE = " + l.value + ": FIRST or LAST expected");
    m.scalar_first = v == "FIRST";
    m.have_qtype = true;
  }
  if (l.key == "ATTITUDE_TYPE") {
    if (v == "QUATERNION") m.columns = 4;
    else if (v == "QUATERNION/DERIVATIVE") m.columns = 8;
    else if (v == "QUATERNION/RATE" || v == "QUATERNION/ANGVEL") m.columns = 7;
    else
      kvnError(path, l.number, "ATTITUDE_TYPE = " + l.value +
                                   ": unsupported attitude type (QUATERNION, QUATERNION/DERIVATIVE, QUATERNION/RATE)");
  }
}

void checkMeta(const std::string& path, int line, const AemMeta& m) {
  const bool ok = (m.a != FrameClass::Body && m.b == FrameClass::Body) ||
                  (m.a == FrameClass::Body && m.b != FrameClass::Body && m.b != FrameClass::Unsupported);
  if (!ok)
    kvnError(path, m.frames_line ? m.frames_line : line,
             "REF_FRAME_A / REF_FRAME_B: one must be ECI or ITRF and the other a body frame");
}

}  // namespace

Telemetry readAem(const std::string& path, const CcsdsReadOptions& options) {
  const std::vector<KvnLine> lines = readKvnLines(path);
  Telemetry tm;
  tm.source = path;
  tm.epoch_utc = options.epoch_utc;
  if (lines.empty() || lines.front().key != "CCSDS_AEM_VERS")
    kvnError(path, lines.empty() ? 1 : lines.front().number, "not an AEM: CCSDS_AEM_VERS expected first");
  checkVersion(path, lines.front());
  enum class State { Header, Meta, BetweenBlocks, Data } st = State::Header;
  AemMeta meta;
  std::optional<JulianDate2> epoch_tai;
  std::unique_ptr<EarthRotation> earth;
  for (size_t i = 1; i < lines.size(); ++i) {
    const KvnLine& l = lines[i];
    if (l.text.rfind("COMMENT", 0) == 0) continue;
    if (st == State::Header || st == State::BetweenBlocks) {
      if (l.text == "META_START") {
        st = State::Meta;
        meta = AemMeta{};
      } else if (l.text == "DATA_START" && st == State::BetweenBlocks) {
        st = State::Data;
      } else if (st == State::Header && l.keyValue() && kHeaderKeys.count(l.key)) {
      } else {
        kvnError(path, l.number, (l.keyValue() ? l.key : l.text) + ": unexpected here");
      }
      continue;
    }
    if (st == State::Meta) {
      if (l.text == "META_STOP") {
        checkMeta(path, l.number, meta);
        if (!meta.have_qtype) kvnError(path, l.number, "QUATERNION_TYPE missing in the metadata");
        tm.attitude_frames.push_back(meta.body);
        st = State::BetweenBlocks;
      } else if (!l.keyValue()) {
        kvnError(path, l.number, "expected KEYWORD = value in the metadata");
      } else {
        metaKey(path, l, options, meta);
      }
      continue;
    }
    if (l.text == "DATA_STOP") {
      st = State::BetweenBlocks;
      continue;
    }
    if (l.keyValue()) kvnError(path, l.number, l.key + ": unexpected keyword in the data");
    const std::vector<std::string> w = splitWords(l.text);
    if (w.size() != meta.columns + 1)
      kvnError(path, l.number, "expected an epoch and " + std::to_string(meta.columns) +
                                   " numbers, got " + std::to_string(w.size() - 1));
    const JulianDate2 tai = kvnEpoch(path, l.number, w[0], meta.scale);
    if (!epoch_tai) {
      if (!tm.epoch_utc) tm.epoch_utc = utcFromTai(tai);
      epoch_tai = taiFromUtc(*tm.epoch_utc);
    }
    double x[4];
    for (size_t k = 0; k < 4; ++k) x[k] = kvnNumber(path, l.number, w[k + 1]);
    for (size_t k = 5; k < w.size(); ++k) kvnNumber(path, l.number, w[k]);
    // Q as written, scalar first; our q_B_from_A = conj(Q) for A2B (header comment).
    const Eigen::Quaterniond Q = meta.scalar_first ? Eigen::Quaterniond(x[0], x[1], x[2], x[3])
                                                   : Eigen::Quaterniond(x[3], x[0], x[1], x[2]);
    const Eigen::Quaterniond q_b_from_a = meta.a2b ? Q.conjugate() : Q;
    const bool body_is_b = meta.b == FrameClass::Body;
    Eigen::Quaterniond q_body_from_ref = body_is_b ? q_b_from_a : q_b_from_a.conjugate();
    TelemetrySample s;
    s.t_s = secondsBetween(*epoch_tai, tai);
    s.line = l.number;
    if ((body_is_b ? meta.a : meta.b) == FrameClass::Ecef) {
      if (!earth) earth = std::make_unique<EarthRotation>(*tm.epoch_utc);
      const Eigen::Quaterniond q_ecef_from_eci(earth->R_ecef_from_eci(s.t_s));
      q_body_from_ref = q_body_from_ref * q_ecef_from_eci;
    }
    s.has_attitude = true;
    s.q_body_from_eci = q_body_from_ref;  // not normalised here: the cleaning step reports it
    s.attitude_frame = static_cast<int>(tm.attitude_frames.size()) - 1;  // this segment's
    tm.samples.push_back(s);
  }
  if (st == State::Meta || st == State::Data)
    kvnError(path, lines.back().number, st == State::Meta ? "metadata block without META_STOP"
                                                          : "data block without DATA_STOP");
  if (tm.samples.empty()) kvnError(path, lines.back().number, "no attitude lines");
  return tm;
}

std::string aemText(const std::vector<std::vector<AemAttitude>>& segments,
                    const JulianDate2& epoch_utc, const std::string& object_name,
                    const std::string& body_frame, const std::string& comment) {
  const MissionClock clock(epoch_utc);
  std::string out = "CCSDS_AEM_VERS = 1.0\nCREATION_DATE = " + formatCcsdsEpochUtc(epoch_utc) +
                    "\nORIGINATOR = VIZIR\n";
  for (const std::vector<AemAttitude>& attitudes : segments) {
    if (attitudes.empty()) continue;
    out += "\nMETA_START\n";
    if (!comment.empty()) out += "COMMENT " + comment + "\n";
    out += "OBJECT_NAME = " + object_name + "\nOBJECT_ID = " + object_name +
           "\nCENTER_NAME = EARTH\nREF_FRAME_A = GCRF\nREF_FRAME_B = " + body_frame +
           "\nATTITUDE_DIR = A2B\nTIME_SYSTEM = UTC\n";
    out += "START_TIME = " + formatCcsdsEpochUtc(clock.utc(attitudes.front().t_s)) + "\n";
    out += "STOP_TIME = " + formatCcsdsEpochUtc(clock.utc(attitudes.back().t_s)) + "\n";
    out += "ATTITUDE_TYPE = QUATERNION\nQUATERNION_TYPE = FIRST\nMETA_STOP\n\nDATA_START\n";
    for (const AemAttitude& a : attitudes) {
      const Eigen::Quaterniond Q = a.q_frame_from_eci.conjugate();  // the A2B rotation (header)
      out += formatCcsdsEpochUtc(clock.utc(a.t_s)) + " " + g17(Q.w()) + " " + g17(Q.x()) + " " +
             g17(Q.y()) + " " + g17(Q.z()) + "\n";
    }
    out += "DATA_STOP\n";
  }
  return out;
}

}  // namespace vizir
