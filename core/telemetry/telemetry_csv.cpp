#include "core/telemetry/telemetry_csv.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string_view>

#include "core/io/csv_writer.hpp"
#include "core/telemetry/telemetry_time.hpp"
#include "core/time/time_scales.hpp"
#include "core/util/errors.hpp"

namespace vizir {
namespace {

/// A line's fields, trimmed of spaces and tabs, with every '"' and '\r' dropped (quotes are
/// not a CSV feature we need: no field holds a comma). Views into `line` (edited in place),
/// written into `out` (reused from row to row: no allocation per row).
void splitCsv(std::string& line, std::vector<std::string_view>& out) {
  if (line.find('"') != std::string::npos || line.find('\r') != std::string::npos)  // memchr, not a per-character find_first_of
    line.erase(std::remove_if(line.begin(), line.end(), [](char c) { return c == '"' || c == '\r'; }),
               line.end());
  out.clear();
  const std::string_view all(line);
  size_t b = 0;
  for (;;) {
    const size_t comma = all.find(',', b);
    std::string_view f = all.substr(b, comma == std::string_view::npos ? std::string_view::npos : comma - b);
    const auto fb = f.find_first_not_of(" \t");
    f = fb == std::string_view::npos ? std::string_view() : f.substr(fb, f.find_last_not_of(" \t") - fb + 1);
    out.push_back(f);
    if (comma == std::string_view::npos) break;
    b = comma + 1;
  }
}

/// The number in `s` (whole field), as strtod reads it: from_chars (no locale, no copy), and
/// strtod for what from_chars does not take (a leading '+', hexadecimal).
std::optional<double> parseNumber(std::string_view s) {
  double x = 0.0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), x);
  if (r.ec == std::errc() && r.ptr == s.data() + s.size()) return x;
  const std::string text(s);
  char* e = nullptr;
  x = std::strtod(text.c_str(), &e);
  if (*e != '\0' || e == text.c_str()) return std::nullopt;
  return x;
}

const char* kR[3] = {"r_eci_x_m", "r_eci_y_m", "r_eci_z_m"};
const char* kV[3] = {"v_eci_x_m_s", "v_eci_y_m_s", "v_eci_z_m_s"};
const char* kQ[4] = {"q_body_from_eci_w", "q_body_from_eci_x", "q_body_from_eci_y",
                     "q_body_from_eci_z"};

}  // namespace

Telemetry readTelemetryCsv(const std::string& path, const std::optional<JulianDate2>& epoch_utc) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot read the file");
  std::error_code size_error;  // the size only guides the reservation of the samples
  const std::uintmax_t file_bytes = std::filesystem::file_size(path, size_error);
  size_t data_bytes = 0;
  Telemetry tm;
  tm.source = path;
  tm.epoch_utc = epoch_utc;
  std::string line;
  if (!std::getline(in, line)) throw InputError(path + ": the file is empty");
  std::vector<std::string_view> f;
  splitCsv(line, f);
  const size_t columns = f.size();
  std::map<std::string, size_t> col;
  for (size_t i = 0; i < f.size(); ++i) {
    const std::string name(f[i]);
    if (col.count(name)) throw InputError(path + ":1: column " + name + " appears twice");
    col[name] = i;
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
  // Column indices looked up once (not per field of every row).
  auto index = [&](const char* name) { return col.count(name) ? col.at(name) : columns; };
  size_t iR[3], iV[3], iQ[4];
  for (int k = 0; k < 3; ++k) iR[k] = index(kR[k]), iV[k] = index(kV[k]);
  for (int k = 0; k < 4; ++k) iQ[k] = index(kQ[k]);
  const size_t iT = index("t_s"), iUtc = index("time_utc"), iPanel = index("panel_angle_deg");
  for (int n = 2; std::getline(in, line); ++n) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    splitCsv(line, f);
    if (f.size() != columns)
      throw InputError(path + ":" + std::to_string(n) + ": " + std::to_string(f.size()) +
                       " fields, the header has " + std::to_string(columns));
    auto field = [&](size_t i, const char* name) -> std::optional<double> {
      const std::string_view s = f[i];
      if (s.empty()) return std::nullopt;
      const std::optional<double> x = parseNumber(s);
      if (!x)
        throw InputError(path + ":" + std::to_string(n) + ": column " + name + ": '" + std::string(s) +
                         "' is not a number");
      return x;
    };
    TelemetrySample s;
    s.line = n;
    if (rel) {
      const auto t = field(iT, "t_s");
      if (!t) throw InputError(path + ":" + std::to_string(n) + ": column t_s is empty");
      s.t_s = *t;
    } else {
      const std::string text(f[iUtc]);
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
    auto block = [&](const char* const* names, const size_t* idx, int k, double* out) {
      int present = 0;
      for (int i = 0; i < k; ++i) {
        const auto x = field(idx[i], names[i]);
        if (x) out[i] = *x, ++present;
      }
      if (present != 0 && present != k)
        throw InputError(path + ":" + std::to_string(n) + ": " + names[0] + " ... " +
                         names[k - 1] + ": some fields are empty");
      return present == k;
    };
    double r[3], v[3], q[4];
    if (has_r && block(kR, iR, 3, r)) s.has_position = true, s.r_eci_m = Eigen::Vector3d(r[0], r[1], r[2]);
    if (has_v && block(kV, iV, 3, v)) s.has_velocity = true, s.v_eci_m_s = Eigen::Vector3d(v[0], v[1], v[2]);
    if (s.has_velocity && !s.has_position)
      throw InputError(path + ":" + std::to_string(n) + ": a velocity without a position");
    if (has_q && block(kQ, iQ, 4, q)) s.has_attitude = true, s.q_body_from_eci = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
    if (has_panel) {
      const auto a = field(iPanel, "panel_angle_deg");
      if (a) s.has_panel = true, s.panel_angle_deg = *a;
    }
    tm.samples.push_back(s);
    data_bytes += line.size() + 1;
    if (tm.samples.size() == 64 && !size_error)  // room for the rest, at the mean row length so far
      tm.samples.reserve(static_cast<size_t>(1.1 * double(file_bytes) / (double(data_bytes) / 64.0)) + 64);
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
