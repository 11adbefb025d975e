#include "core/telemetry/ccsds_kvn.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/frames/celestial_frames.hpp"
#include "core/util/errors.hpp"

namespace vizir {
namespace {
bool startsWith(const std::string& s, const std::string& p) { return s.rfind(p, 0) == 0; }
}  // namespace

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

std::string upper(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::toupper(c); });
  return s;
}

std::vector<KvnLine> readKvnLines(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot read the file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return kvnLinesOf(ss.str());
}

std::vector<KvnLine> kvnLinesOf(const std::string& text) {
  std::istringstream in(text);
  std::vector<KvnLine> lines;
  std::string raw;
  for (int n = 1; std::getline(in, raw); ++n) {
    KvnLine l;
    l.number = n;
    l.text = trim(raw);
    if (l.text.empty()) continue;
    const auto eq = l.text.find('=');
    if (eq != std::string::npos && !startsWith(l.text, "COMMENT")) {
      l.key = upper(trim(l.text.substr(0, eq)));
      l.value = trim(l.text.substr(eq + 1));
    }
    lines.push_back(std::move(l));
  }
  return lines;
}

std::vector<std::string> splitWords(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> w;
  for (std::string s; in >> s;) w.push_back(s);
  return w;
}

void kvnError(const std::string& path, int line, const std::string& message, DiagnosticCode code) {
  throwAtLine(path, line, message, code);
}

double kvnNumber(const std::string& path, int line, const std::string& word) {
  const char* b = word.c_str();
  char* e = nullptr;
  const double x = std::strtod(b, &e);
  if (e == b || *e != '\0') kvnError(path, line, "'" + word + "' is not a number", DiagnosticCode::WrongType);
  return x;
}

double kvnNumber(const std::string& path, int line, const std::string& field, const std::string& word) {
  const char* b = word.c_str();
  char* e = nullptr;
  const double x = std::strtod(b, &e);
  if (e == b || *e != '\0') kvnError(path, line, field + " = '" + word + "': not a number", DiagnosticCode::WrongType);
  return x;
}

FrameClass classifyFrame(const std::string& name) {
  const std::string u = upper(name);
  if (const auto f = celestialFrameNamed(u)) return earthFixed(*f) ? FrameClass::Ecef : FrameClass::Eci;
  for (const char* p : {"SC_BODY", "INSTRUMENT", "SENSOR", "STAR_TRACKER", "STARTRACKER", "GYRO", "IMU_FRAME",
                        "ACC", "AST", "CSS", "DSS", "ESA", "MTA", "RW", "SA", "TAM", "ACTUATOR"})
    if (u == p || (startsWith(u, p) && u.size() > std::string(p).size() + 1 && u[std::string(p).size()] == '_'))
      return FrameClass::Body;
  return FrameClass::Unsupported;
}

void checkVersion(const std::string& path, const KvnLine& l) {
  const std::string v = l.value;
  if (v != "1.0" && v != "2.0" && v != "3.0" && v != "1" && v != "2" && v != "3")
    kvnError(path, l.number, l.key + " = " + v + ": unsupported version (1.0, 2.0 and 3.0 are)", DiagnosticCode::UnknownName);
}

void checkCenter(const std::string& path, const KvnLine& l, const CcsdsReadOptions& o) {
  if (upper(l.value) != "EARTH" && !o.allow_any_center)
    kvnError(path, l.number, "CENTER_NAME = " + l.value +
                                 ": the centre is not the Earth (only EARTH-centred states are replayed)", DiagnosticCode::UnknownName);
}

TimeSystem checkTimeSystem(const std::string& path, const KvnLine& l) {
  const auto ts = parseTimeSystem(l.value);
  const std::string u = upper(l.value);
  if (!ts && (u == "MRT" || u == "MET" || u == "SCLK"))
    kvnError(path, l.number, "TIME_SYSTEM = " + l.value + ": times relative to a mission reference epoch that the file "
                                                          "does not give (ODM 502.0-B-2 annex A): not supported", DiagnosticCode::UnknownName);
  if (!ts)
    kvnError(path, l.number, "TIME_SYSTEM = " + l.value + ": unsupported time system (UTC, TAI, TT, GPS)", DiagnosticCode::UnknownName);
  return *ts;
}

JulianDate2 kvnEpoch(const std::string& path, int line, const std::string& word, TimeSystem scale) {
  const auto tai = parseEpochAsTai(word, scale);
  if (!tai) kvnError(path, line, "'" + word + "' is not a valid epoch (YYYY-MM-DDThh:mm:ss.s)", DiagnosticCode::WrongType);
  return *tai;
}

TaiInstant kvnInstant(const std::string& path, int line, const std::string& word, TimeSystem scale) {
  const auto t = parseEpochExact(word, scale);
  if (!t) kvnError(path, line, "'" + word + "' is not a valid epoch (YYYY-MM-DDThh:mm:ss.s or YYYY-DDDThh:mm:ss.s)", DiagnosticCode::WrongType);
  return *t;
}

CcsdsTimeBase::CcsdsTimeBase(const CcsdsReadOptions& o) {
  if (o.epoch_utc) epoch_ = instantOfUtc(*o.epoch_utc);
}

double CcsdsTimeBase::seconds(const TaiInstant& t) {
  if (!epoch_) epoch_ = t;
  return secondsBetween(*epoch_, t);
}

std::optional<JulianDate2> CcsdsTimeBase::epochUtc() const {
  if (!epoch_) return std::nullopt;
  return utcOf(*epoch_);
}

void checkMessageHeader(const CcsdsMessage& m) {
  checkVersion(m.path, KvnLine{m.version.line, m.version.key + " = " + m.version.value, m.version.key, m.version.value});
  for (const CcsdsField& f : m.header)
    if (f.key != "CREATION_DATE" && f.key != "ORIGINATOR" && f.key != "CLASSIFICATION" && f.key != "MESSAGE_ID")
      kvnError(m.path, f.line, f.key + ": unknown " + m.kind +
                                   " header keyword (CREATION_DATE, ORIGINATOR, CLASSIFICATION, MESSAGE_ID)", DiagnosticCode::UnknownKey);
}

const CcsdsField& requireMeta(const CcsdsMessage& m, const CcsdsSegment& s, const std::string& key) {
  const CcsdsField* f = findField(s.meta, key);
  if (!f) kvnError(m.path, s.line, key + " missing in the metadata block", DiagnosticCode::MissingKey);
  return *f;
}

TimeSystem segmentTimeSystem(const CcsdsMessage& m, const CcsdsSegment& s, std::optional<CcsdsField>& first) {
  const CcsdsField& f = requireMeta(m, s, "TIME_SYSTEM");
  if (first && upper(first->value) != upper(f.value))
    kvnError(m.path, f.line, "TIME_SYSTEM = " + f.value + ": inconsistent with the first segment's " +
                                 first->value + " (line " + std::to_string(first->line) + ")");
  if (!first) first = f;
  return checkTimeSystem(m.path, KvnLine{f.line, f.key + " = " + f.value, f.key, f.value});
}

}  // namespace vizir
