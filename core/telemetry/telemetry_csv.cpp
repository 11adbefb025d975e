#include "core/telemetry/telemetry_csv.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "core/io/csv_writer.hpp"
#include "core/telemetry/telemetry_time.hpp"
#include "core/time/time_scales.hpp"
#include "core/util/errors.hpp"

namespace vizir {
namespace {

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : line) {
    if (c == ',') {
      out.push_back(cur);
      cur.clear();
    } else if (c != '\r' && c != '"') {
      cur += c;
    }
  }
  out.push_back(cur);
  for (std::string& s : out) {
    const auto b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t");
    s = b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
  }
  return out;
}

const char* kR[3] = {"r_eci_x_m", "r_eci_y_m", "r_eci_z_m"};
const char* kV[3] = {"v_eci_x_m_s", "v_eci_y_m_s", "v_eci_z_m_s"};
const char* kQ[4] = {"q_body_from_eci_w", "q_body_from_eci_x", "q_body_from_eci_y",
                     "q_body_from_eci_z"};

}  // namespace

Telemetry readTelemetryCsv(const std::string& path, const std::optional<JulianDate2>& epoch_utc) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot read the file");
  Telemetry tm;
  tm.source = path;
  tm.epoch_utc = epoch_utc;
  std::string line;
  if (!std::getline(in, line)) throw InputError(path + ": the file is empty");
  const std::vector<std::string> header = splitCsv(line);
  std::map<std::string, size_t> col;
  for (size_t i = 0; i < header.size(); ++i) {
    if (col.count(header[i])) throw InputError(path + ":1: column " + header[i] + " appears twice");
    col[header[i]] = i;
  }
  auto need = [&](const char* const* names, int n, const char* block) {
    int found = 0;
    for (int k = 0; k < n; ++k) found += col.count(names[k]) ? 1 : 0;
    if (found != 0 && found != n)
      throw InputError(path + ":1: the " + std::string(block) + " block is incomplete (needs " +
                       names[0] + " ... " + names[n - 1] + ")");
    return found == n;
  };
  const bool has_r = need(kR, 3, "position"), has_v = need(kV, 3, "velocity"),
             has_q = need(kQ, 4, "attitude");
  const bool has_panel = col.count("panel_angle_deg") > 0;
  const bool rel = col.count("t_s") > 0;
  if (!rel && !col.count("time_utc"))
    throw InputError(path + ":1: no time column (t_s or time_utc)");
  if (has_v && !has_r) throw InputError(path + ":1: velocity columns without the position columns");
  if (!has_r && !has_q)
    throw InputError(path + ":1: neither the position block (r_eci_*_m) nor the attitude block (q_body_from_eci_*)");
  std::optional<JulianDate2> epoch_tai;
  if (tm.epoch_utc) epoch_tai = taiFromUtc(*tm.epoch_utc);
  for (int n = 2; std::getline(in, line); ++n) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::vector<std::string> f = splitCsv(line);
    if (f.size() != header.size())
      throw InputError(path + ":" + std::to_string(n) + ": " + std::to_string(f.size()) +
                       " fields, the header has " + std::to_string(header.size()));
    auto field = [&](const std::string& name) -> std::optional<double> {
      const std::string& s = f[col.at(name)];
      if (s.empty()) return std::nullopt;
      char* e = nullptr;
      const double x = std::strtod(s.c_str(), &e);
      if (*e != '\0' || e == s.c_str())
        throw InputError(path + ":" + std::to_string(n) + ": column " + name + ": '" + s +
                         "' is not a number");
      return x;
    };
    TelemetrySample s;
    s.line = n;
    if (rel) {
      const auto t = field("t_s");
      if (!t) throw InputError(path + ":" + std::to_string(n) + ": column t_s is empty");
      s.t_s = *t;
    } else {
      const std::string& text = f[col.at("time_utc")];
      const auto tai = parseEpochAsTai(text, TimeSystem::Utc);
      if (!tai)
        throw InputError(path + ":" + std::to_string(n) + ": column time_utc: '" + text +
                         "' is not a valid UTC time");
      if (!epoch_tai) {
        tm.epoch_utc = utcFromTai(*tai);
        epoch_tai = *tai;
      }
      s.t_s = secondsBetween(*epoch_tai, *tai);
    }
    auto block = [&](const char* const* names, int k, double* out) {
      int present = 0;
      for (int i = 0; i < k; ++i) {
        const auto x = field(names[i]);
        if (x) out[i] = *x, ++present;
      }
      if (present != 0 && present != k)
        throw InputError(path + ":" + std::to_string(n) + ": " + names[0] + " ... " +
                         names[k - 1] + ": some fields are empty");
      return present == k;
    };
    double r[3], v[3], q[4];
    if (has_r && block(kR, 3, r)) s.has_position = true, s.r_eci_m = Eigen::Vector3d(r[0], r[1], r[2]);
    if (has_v && block(kV, 3, v)) s.has_velocity = true, s.v_eci_m_s = Eigen::Vector3d(v[0], v[1], v[2]);
    if (s.has_velocity && !s.has_position)
      throw InputError(path + ":" + std::to_string(n) + ": a velocity without a position");
    if (has_q && block(kQ, 4, q)) s.has_attitude = true, s.q_body_from_eci = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
    if (has_panel) {
      const auto a = field("panel_angle_deg");
      if (a) s.has_panel = true, s.panel_angle_deg = *a;
    }
    tm.samples.push_back(s);
  }
  if (tm.samples.empty()) throw InputError(path + ": no data rows");
  return tm;
}

std::string telemetryCsvText(const Telemetry& tm) {
  bool r = false, v = false, q = false, p = false;
  for (const TelemetrySample& s : tm.samples)
    r |= s.has_position, v |= s.has_velocity, q |= s.has_attitude, p |= s.has_panel;
  std::vector<std::string> cols{"t_s"};
  if (tm.epoch_utc) cols.push_back("time_utc");
  if (r) cols.insert(cols.end(), kR, kR + 3);
  if (v) cols.insert(cols.end(), kV, kV + 3);
  if (q) cols.insert(cols.end(), kQ, kQ + 4);
  if (p) cols.push_back("panel_angle_deg");
  std::ostringstream out;
  writeCsvHeader(out, cols);
  std::optional<MissionClock> clock;
  if (tm.epoch_utc) clock.emplace(*tm.epoch_utc);
  for (const TelemetrySample& s : tm.samples) {
    CsvRow row;
    row.add(s.t_s);
    if (clock) row.add(formatUtcIso8601(clock->utc(s.t_s)));
    auto vec = [&](bool block, bool has, const Eigen::Vector3d& x) {
      if (!block) return;
      for (int k = 0; k < 3; ++k) has ? row.add(x[k]) : row.empty();
    };
    vec(r, s.has_position, s.r_eci_m);
    vec(v, s.has_velocity, s.v_eci_m_s);
    if (q) {
      const Eigen::Quaterniond& a = s.q_body_from_eci;
      for (double x : {a.w(), a.x(), a.y(), a.z()}) s.has_attitude ? row.add(x) : row.empty();
    }
    if (p) s.has_panel ? row.add(s.panel_angle_deg) : row.empty();
    writeCsvRow(out, row);
  }
  return out.str();
}

}  // namespace vizir
