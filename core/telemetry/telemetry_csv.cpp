#include "core/telemetry/telemetry_csv.hpp"

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string_view>

#include "core/io/csv_writer.hpp"
#include "core/telemetry/line_blocks.hpp"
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

/// The header's columns, looked up once (not per field of every row), and the epoch of
/// time_utc rows.
struct CsvLayout {
  size_t columns = 0;
  bool has_r = false, has_v = false, has_q = false, has_panel = false;
  bool rel = false;  ///< t_s times (else time_utc)
  size_t iR[3], iV[3], iQ[4], iT = 0, iUtc = 0, iPanel = 0;
  std::optional<JulianDate2> epoch_tai;
};

/// The header row (line 1) read into a layout; InputError naming the file when it is wrong.
CsvLayout csvLayout(const std::string& path, std::string& header) {
  std::vector<std::string_view> f;
  splitCsv(header, f);
  CsvLayout c;
  c.columns = f.size();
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
  c.has_r = need(kR, 3, "position");
  c.has_v = need(kV, 3, "velocity");
  c.has_q = need(kQ, 4, "attitude");
  c.has_panel = col.count("panel_angle_deg") > 0;
  c.rel = col.count("t_s") > 0;
  if (!c.rel && !col.count("time_utc"))
    throw InputError(path + ":1: no time column (t_s or time_utc)");
  if (c.has_v && !c.has_r) throw InputError(path + ":1: velocity columns without the position columns");
  if (!c.has_r && !c.has_q)
    throw InputError(path + ":1: neither the position block (r_eci_*_m) nor the attitude block (q_body_from_eci_*)");
  auto index = [&](const char* name) { return col.count(name) ? col.at(name) : c.columns; };
  for (int k = 0; k < 3; ++k) c.iR[k] = index(kR[k]), c.iV[k] = index(kV[k]);
  for (int k = 0; k < 4; ++k) c.iQ[k] = index(kQ[k]);
  c.iT = index("t_s");
  c.iUtc = index("time_utc");
  c.iPanel = index("panel_angle_deg");
  return c;
}

/// What is wrong with a row: the text after "file:line: " (the line is only known in file
/// order, when its block is consumed).
struct RowError {
  std::string what;
};

bool blank(std::string_view line) { return line.find_first_not_of(" \t\r") == std::string_view::npos; }

/// A row's time as TAI (time_utc rows).
JulianDate2 rowTai(const CsvLayout& c, const std::vector<std::string_view>& f) {
  const std::string text(f[c.iUtc]);
  const auto tai = parseEpochAsTai(text, TimeSystem::Utc);
  if (!tai) throw RowError{"column time_utc: '" + text + "' is not a valid UTC time"};
  return *tai;
}

/// One data row (not blank) into s (all but its line), or RowError. `f` is reused from row to row.
void parseRow(const CsvLayout& c, std::string& line, std::vector<std::string_view>& f, TelemetrySample& s) {
  splitCsv(line, f);
  if (f.size() != c.columns)
    throw RowError{std::to_string(f.size()) + " fields, the header has " + std::to_string(c.columns)};
  auto field = [&](size_t i, const char* name) -> std::optional<double> {
    const std::string_view text = f[i];
    if (text.empty()) return std::nullopt;
    const std::optional<double> x = parseNumber(text);
    if (!x) throw RowError{"column " + std::string(name) + ": '" + std::string(text) + "' is not a number"};
    return x;
  };
  if (c.rel) {
    const auto t = field(c.iT, "t_s");
    if (!t) throw RowError{"column t_s is empty"};
    s.t_s = *t;
  } else {
    // No epoch only when the file's first row has no valid time: its error is reported first.
    const JulianDate2 tai = rowTai(c, f);
    s.t_s = c.epoch_tai ? secondsBetween(*c.epoch_tai, tai) : 0.0;
  }
  auto block = [&](const char* const* names, const size_t* idx, int k, double* out) {
    int present = 0;
    for (int i = 0; i < k; ++i) {
      const auto x = field(idx[i], names[i]);
      if (x) out[i] = *x, ++present;
    }
    if (present != 0 && present != k)
      throw RowError{std::string(names[0]) + " ... " + names[k - 1] + ": some fields are empty"};
    return present == k;
  };
  double r[3] = {}, v[3] = {}, q[4] = {};
  if (c.has_r && block(kR, c.iR, 3, r)) s.has_position = true, s.r_eci_m = Eigen::Vector3d(r[0], r[1], r[2]);
  if (c.has_v && block(kV, c.iV, 3, v)) s.has_velocity = true, s.v_eci_m_s = Eigen::Vector3d(v[0], v[1], v[2]);
  if (s.has_velocity && !s.has_position) throw RowError{"a velocity without a position"};
  if (c.has_q && block(kQ, c.iQ, 4, q)) s.has_attitude = true, s.q_body_from_eci = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
  if (c.has_panel) {
    const auto a = field(c.iPanel, "panel_angle_deg");
    if (a) s.has_panel = true, s.panel_angle_deg = *a;
  }
}

/// A block's rows: its samples (line: within the block, from 0) up to its first bad row.
struct CsvRows {
  std::vector<TelemetrySample> samples;
  size_t bytes = 0;  ///< of the rows read
  std::optional<RowError> error;
  int error_line = 0;  ///< within the block
};

void parseRows(const CsvLayout& c, std::string_view text, CsvRows& out) {
  out.samples.clear();
  out.bytes = 0;
  out.error.reset();
  std::string line;
  std::vector<std::string_view> f;
  int n = 0;
  for (size_t b = 0; b < text.size(); ++n) {
    size_t e = text.find('\n', b);
    if (e == std::string_view::npos) e = text.size();
    line.assign(text.data() + b, e - b);
    b = e + 1;
    if (blank(line)) continue;
    TelemetrySample s;
    s.line = n;
    try {
      parseRow(c, line, f, s);
    } catch (RowError& error) {
      out.error = std::move(error);
      out.error_line = n;
      return;
    }
    out.samples.push_back(s);
    out.bytes += line.size() + 1;
  }
}

}  // namespace

Telemetry readTelemetryCsv(const std::string& path, const std::optional<JulianDate2>& epoch_utc,
                           const CsvReading& reading) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot read the file");
  std::error_code size_error;
  const std::uintmax_t file_bytes = std::filesystem::file_size(path, size_error);
  if (size_error) throw InputError(path + ": cannot read the file (" + size_error.message() + ")");
  Telemetry tm;
  tm.source = path;
  tm.epoch_utc = epoch_utc;
  std::string line;
  if (!std::getline(in, line)) throw InputError(path + ": the file is empty");
  const std::uint64_t data_offset = in.eof() ? file_bytes : static_cast<std::uint64_t>(in.tellg());
  CsvLayout layout = csvLayout(path, line);
  if (tm.epoch_utc) layout.epoch_tai = taiFromUtc(*tm.epoch_utc);
  if (!layout.rel && !layout.epoch_tai) {  // the first row's time becomes the epoch
    std::vector<std::string_view> f;
    while (std::getline(in, line) && blank(line)) {
    }
    splitCsv(line, f);
    try {
      if (in && f.size() == layout.columns) layout.epoch_tai = rowTai(layout, f);
    } catch (const RowError&) {  // reported when its block is read
    }
    if (layout.epoch_tai) tm.epoch_utc = utcFromTai(*layout.epoch_tai);
  }
  in.close();
  readLineBlocks<CsvRows>(
      path, file_bytes, data_offset, 2, std::max<std::uint64_t>(1, reading.block_bytes), reading.threads,
      [&](std::string_view text, CsvRows& rows) { parseRows(layout, text, rows); },
      [&](CsvRows& rows, int first_line) {
        if (rows.error)
          throw InputError(path + ":" + std::to_string(first_line + rows.error_line) + ": " + rows.error->what);
        if (tm.samples.empty() && !rows.samples.empty())  // room for the rest, at this block's mean row length
          tm.samples.reserve(static_cast<size_t>(1.1 * double(file_bytes - data_offset) /
                                                 (double(rows.bytes) / double(rows.samples.size()))) + 64);
        for (TelemetrySample& s : rows.samples) {
          s.line += first_line;
          tm.samples.push_back(s);
        }
      });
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
