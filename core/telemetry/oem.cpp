#include "core/telemetry/oem.hpp"

#include <cstdio>
#include <set>

#include "core/frames/earth_rotation.hpp"
#include "core/frames/eci_ecef.hpp"
#include "core/time/time_scales.hpp"

namespace vizir {
namespace {

const std::set<std::string> kHeaderKeys = {"CREATION_DATE", "ORIGINATOR", "CLASSIFICATION",
                                           "MESSAGE_ID"};
const std::set<std::string> kMetaKeys = {
    "OBJECT_NAME", "OBJECT_ID", "CENTER_NAME", "REF_FRAME", "REF_FRAME_EPOCH", "TIME_SYSTEM",
    "START_TIME", "USEABLE_START_TIME", "USEABLE_STOP_TIME", "STOP_TIME", "INTERPOLATION",
    "INTERPOLATION_DEGREE"};

std::string g17(double x) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", x);
  return b;
}

}  // namespace

Telemetry readOem(const std::string& path, const CcsdsReadOptions& options) {
  const std::vector<KvnLine> lines = readKvnLines(path);
  Telemetry tm;
  tm.source = path;
  tm.epoch_utc = options.epoch_utc;
  if (lines.empty() || lines.front().key != "CCSDS_OEM_VERS")
    kvnError(path, lines.empty() ? 1 : lines.front().number, "not an OEM: CCSDS_OEM_VERS expected first");
  checkVersion(path, lines.front());
  enum class State { Header, Meta, Data, Covariance } st = State::Header;
  TimeSystem scale = TimeSystem::Utc;
  FrameClass frame = FrameClass::Eci;
  bool have_meta = false;
  std::optional<JulianDate2> epoch_tai;
  std::unique_ptr<EarthRotation> earth;
  for (size_t i = 1; i < lines.size(); ++i) {
    const KvnLine& l = lines[i];
    if (l.text.rfind("COMMENT", 0) == 0) continue;
    if (l.text == "META_START") {
      if (st == State::Meta) kvnError(path, l.number, "META_START inside a metadata block");
      st = State::Meta;
      have_meta = false;
      continue;
    }
    if (st == State::Covariance) {
      if (l.text == "COVARIANCE_STOP") st = State::Data;
      continue;
    }
    if (st == State::Meta) {
      if (l.text == "META_STOP") {
        if (!have_meta) kvnError(path, l.number, "META_STOP without CENTER_NAME and REF_FRAME");
        st = State::Data;
        continue;
      }
      if (!l.keyValue()) kvnError(path, l.number, "expected KEYWORD = value in the metadata");
      if (!kMetaKeys.count(l.key)) kvnError(path, l.number, l.key + ": unknown OEM metadata keyword");
      if (l.key == "CENTER_NAME") checkCenter(path, l, options), have_meta = true;
      if (l.key == "TIME_SYSTEM") scale = checkTimeSystem(path, l);
      if (l.key == "REF_FRAME") {
        frame = classifyFrame(l.value);
        if (frame != FrameClass::Eci && frame != FrameClass::Ecef)
          kvnError(path, l.number, "REF_FRAME = " + l.value +
                                       ": unsupported frame (EME2000, ICRF, GCRF or ITRF)");
      }
      if (l.key == "REF_FRAME_EPOCH") kvnError(path, l.number, "REF_FRAME_EPOCH: not supported");
      continue;
    }
    if (st == State::Header) {
      if (!l.keyValue() || !kHeaderKeys.count(l.key))
        kvnError(path, l.number, (l.keyValue() ? l.key : l.text) + ": unexpected in the OEM header");
      continue;
    }
    if (l.text == "COVARIANCE_START") {
      st = State::Covariance;
      continue;
    }
    if (l.keyValue()) kvnError(path, l.number, l.key + ": unexpected keyword in the data");
    const std::vector<std::string> w = splitWords(l.text);
    if (w.size() != 7 && w.size() != 10)
      kvnError(path, l.number, "a state line needs an epoch and 6 (or 9) numbers, got " +
                                   std::to_string(w.size() - 1));
    const JulianDate2 tai = kvnEpoch(path, l.number, w[0], scale);
    if (!epoch_tai) {
      if (!tm.epoch_utc) tm.epoch_utc = utcFromTai(tai);
      epoch_tai = taiFromUtc(*tm.epoch_utc);
    }
    double x[9];
    for (size_t k = 1; k < w.size(); ++k) x[k - 1] = kvnNumber(path, l.number, w[k]) * 1000.0;
    TelemetrySample s;
    s.t_s = secondsBetween(*epoch_tai, tai);
    s.line = l.number;
    s.has_position = s.has_velocity = true;
    s.r_eci_m = Eigen::Vector3d(x[0], x[1], x[2]);
    s.v_eci_m_s = Eigen::Vector3d(x[3], x[4], x[5]);
    if (frame == FrameClass::Ecef) {
      if (!earth) earth = std::make_unique<EarthRotation>(*tm.epoch_utc);
      const StateEci e = ecefToEci(StateEcef{s.r_eci_m, s.v_eci_m_s, Eigen::Vector3d::Zero()}, *earth, s.t_s);
      s.r_eci_m = e.r_m;
      s.v_eci_m_s = e.v_m_s;
    }
    tm.samples.push_back(s);
  }
  if (st == State::Meta) kvnError(path, lines.back().number, "metadata block without META_STOP");
  if (tm.samples.empty()) kvnError(path, lines.back().number, "no state lines");
  return tm;
}

std::string oemText(const std::vector<OemState>& states, const JulianDate2& epoch_utc,
                    const std::string& object_name) {
  const MissionClock clock(epoch_utc);
  std::string out = "CCSDS_OEM_VERS = 2.0\nCREATION_DATE = " + formatCcsdsEpochUtc(epoch_utc) +
                    "\nORIGINATOR = VIZIR\n\nMETA_START\nOBJECT_NAME = " + object_name +
                    "\nOBJECT_ID = " + object_name +
                    "\nCENTER_NAME = EARTH\nREF_FRAME = GCRF\nTIME_SYSTEM = UTC\n";
  if (!states.empty()) {
    out += "START_TIME = " + formatCcsdsEpochUtc(clock.utc(states.front().t_s)) + "\n";
    out += "STOP_TIME = " + formatCcsdsEpochUtc(clock.utc(states.back().t_s)) + "\n";
  }
  out += "META_STOP\n\nCOMMENT positions km, velocities km/s, ECI = GCRF (interfaces.md)\n";
  for (const OemState& s : states) {
    out += formatCcsdsEpochUtc(clock.utc(s.t_s));
    for (int k = 0; k < 3; ++k) out += " " + g17(s.state.r_m[k] / 1000.0);
    for (int k = 0; k < 3; ++k) out += " " + g17(s.state.v_m_s[k] / 1000.0);
    out += "\n";
  }
  return out;
}

}  // namespace vizir
