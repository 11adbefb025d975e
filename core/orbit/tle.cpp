#include "core/orbit/tle.hpp"

#include <erfa.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>

namespace vizir {
namespace {

constexpr double kTwoPi = 6.283185307179586476925287;

struct Line {
  const std::string& text;
  int line_no;  // 1 or 2

  [[noreturn]] void fail(int column, const std::string& problem) const {
    throw TleError(line_no, column, problem);
  }
  /// Columns [from, to] (1-based, inclusive) as written.
  std::string field(int from, int to) const {
    return text.substr(static_cast<size_t>(from - 1), static_cast<size_t>(to - from + 1));
  }
  static std::string trimmed(const std::string& s) {
    const auto b = s.find_first_not_of(' ');
    if (b == std::string::npos) return std::string();
    return s.substr(b, s.find_last_not_of(' ') - b + 1);
  }
  /// A decimal number filling columns [from, to] (leading blanks allowed, none inside).
  double number(int from, int to, const char* what, bool blank_is_zero = false) const {
    const std::string f = trimmed(field(from, to));
    if (f.empty()) {
      if (blank_is_zero) return 0.0;
      fail(from, std::string(what) + " (columns " + std::to_string(from) + "-" + std::to_string(to) + ") is blank");
    }
    bool digit = false;
    for (size_t i = 0; i < f.size(); ++i) {
      const char c = f[i];
      const bool sign = (c == '+' || c == '-') && i == 0;
      digit = digit || std::isdigit(static_cast<unsigned char>(c));
      if (!sign && c != '.' && !std::isdigit(static_cast<unsigned char>(c)))
        fail(from + static_cast<int>(field(from, to).find(c)),
             std::string(what) + " (columns " + std::to_string(from) + "-" + std::to_string(to) + ") '" +
                 f + "' is not a number");
    }
    if (!digit || std::count(f.begin(), f.end(), '.') > 1)
      fail(from, std::string(what) + " (columns " + std::to_string(from) + "-" + std::to_string(to) + ") '" + f +
                     "' is not a number");
    return std::strtod(f.c_str(), nullptr);
  }
  int integer(int from, int to, const char* what, bool blank_is_zero) const {
    const std::string f = trimmed(field(from, to));
    if (f.empty() && blank_is_zero) return 0;
    const bool digits = !f.empty() && std::all_of(f.begin(), f.end(), [](char c) {
      return std::isdigit(static_cast<unsigned char>(c)) != 0;
    });
    if (!digits)
      fail(from, std::string(what) + " (columns " + std::to_string(from) + "-" + std::to_string(to) + ") '" + f +
                     "' is not a whole number");
    return std::atoi(f.c_str());
  }
  /// The "assumed decimal point" form SMMMMMSE of columns [from, from + 7]: +-0.MMMMM x 10^(+-E).
  double exponential(int from, const char* what) const {
    const std::string f = field(from, from + 7);
    const std::string where = std::string(what) + " (columns " + std::to_string(from) + "-" + std::to_string(from + 7) + ") '" + f + "'";
    const char s = f[0];
    if (s != ' ' && s != '+' && s != '-') fail(from, where + ": column " + std::to_string(from) + " must be a sign or blank");
    std::string mantissa = f.substr(1, 5);
    for (char& c : mantissa) {
      if (c == ' ') c = '0';
      if (!std::isdigit(static_cast<unsigned char>(c))) fail(from + 1, where + ": the mantissa must be 5 digits");
    }
    const char es = f[6], ed = f[7];
    if (es != '+' && es != '-' && es != ' ')
      fail(from + 6, where + ": column " + std::to_string(from + 6) + " must be the exponent's sign");
    if (!std::isdigit(static_cast<unsigned char>(ed))) fail(from + 7, where + ": the exponent must be a digit");
    const double m = std::atof(("0." + mantissa).c_str()) * (s == '-' ? -1.0 : 1.0);
    return m * std::pow(10.0, (es == '-' ? -1 : 1) * (ed - '0'));
  }
  void expect(int column, char c, const char* what) const {
    if (text[static_cast<size_t>(column - 1)] != c)
      fail(column, std::string("column ") + std::to_string(column) + " must be " +
                       (c == ' ' ? std::string("blank") : "'" + std::string(1, c) + "'") + " (" + what + ")");
  }
  void angle(int from, int to, const char* what, double max_deg, double& out) const {
    out = number(from, to, what);
    if (!(out >= 0.0 && out <= max_deg))
      fail(from, std::string(what) + " " + trimmed(field(from, to)) + " deg is outside [0, " +
                     std::to_string(static_cast<int>(max_deg)) + "]");
  }
};

void checkShape(const std::string& text, int number, bool checksum) {
  const Line l{text, number};
  for (size_t i = 0; i < text.size(); ++i)
    if (static_cast<unsigned char>(text[i]) < 32 || static_cast<unsigned char>(text[i]) > 126)
      l.fail(static_cast<int>(i) + 1, "a control or non-ASCII character (a TLE line is 69 printable characters)");
  if (text.size() != 69)
    l.fail(static_cast<int>(std::min<size_t>(text.size(), 69)) + 1,
           "the line has " + std::to_string(text.size()) + " characters, a TLE line has 69");
  if (text[0] != '0' + number)
    l.fail(1, std::string("line ") + std::to_string(number) + " must begin with '" + std::to_string(number) + "'");
  if (checksum) {
    const char c = text[68];
    if (!std::isdigit(static_cast<unsigned char>(c))) l.fail(69, "column 69 must be the checksum digit");
    const int sum = tleChecksum(text);
    if (c - '0' != sum)
      l.fail(69, "checksum " + std::string(1, c) + " does not match the line's (columns 1-68 sum to " +
                     std::to_string(sum) + " mod 10)");
  }
}

std::string satelliteNumber(const Line& l) {
  const std::string f = l.field(3, 7);
  const bool alpha5 = std::isupper(static_cast<unsigned char>(f[0])) && f[0] != 'I' && f[0] != 'O';
  for (size_t i = alpha5 ? 1 : 0; i < f.size(); ++i)
    if (!std::isdigit(static_cast<unsigned char>(f[i])) && !(f[i] == ' ' && i < 4))
      l.fail(3, "satellite number (columns 3-7) '" + f + "' is not a catalogue number");
  return Line::trimmed(f);
}

}  // namespace

TleError::TleError(int line, int column, const std::string& problem)
    : InputError("line " + std::to_string(line) + ", column " + std::to_string(column) + ": " + problem),
      line_(line), column_(column), problem_(problem) {}

int tleChecksum(const std::string& line) {
  int sum = 0;
  for (size_t i = 0; i < 68 && i < line.size(); ++i) {
    const char c = line[i];
    if (std::isdigit(static_cast<unsigned char>(c))) sum += c - '0';
    if (c == '-') sum += 1;
  }
  return sum % 10;
}

Tle parseTle(const std::string& line1, const std::string& line2, const TleParseOptions& o) {
  checkShape(line1, 1, o.check_checksum);
  checkShape(line2, 2, o.check_checksum);
  Tle t;
  const Line a{line1, 1}, b{line2, 2};
  // line 1
  a.expect(2, ' ', "after the line number");
  t.satellite_number = satelliteNumber(a);
  t.classification = line1[7];
  if (t.classification != 'U' && t.classification != 'C' && t.classification != 'S' && t.classification != ' ')
    a.fail(8, std::string("classification '") + t.classification + "' is not U, C or S");
  if (t.classification == ' ') t.classification = 'U';
  a.expect(9, ' ', "after the classification");
  t.international_designator = Line::trimmed(a.field(10, 17));
  a.expect(18, ' ', "after the international designator");
  const int yy = a.integer(19, 20, "epoch year", false);
  t.epoch_year = yy < 57 ? 2000 + yy : 1900 + yy;
  t.epoch_day = a.number(21, 32, "epoch day of the year");
  if (line1[23] != '.') a.fail(24, "the epoch day (columns 21-32) needs its decimal point in column 24");
  const double days_in_year = (t.epoch_year % 4 == 0 && (t.epoch_year % 100 != 0 || t.epoch_year % 400 == 0)) ? 366.0 : 365.0;
  if (!(t.epoch_day >= 1.0 && t.epoch_day < days_in_year + 1.0))
    a.fail(21, "epoch day " + Line::trimmed(a.field(21, 32)) + " is not a day of " + std::to_string(t.epoch_year));
  a.expect(33, ' ', "after the epoch");
  t.ndot_rev_day2 = a.number(34, 43, "first derivative of the mean motion");
  a.expect(44, ' ', "after the first derivative");
  t.nddot_rev_day3 = a.exponential(45, "second derivative of the mean motion");
  a.expect(53, ' ', "after the second derivative");
  t.bstar_per_er = a.exponential(54, "B* drag term");
  a.expect(62, ' ', "after B*");
  if (line1[62] != ' ' && !std::isdigit(static_cast<unsigned char>(line1[62])))
    a.fail(63, std::string("ephemeris type '") + line1[62] + "' is not a digit");
  a.expect(64, ' ', "after the ephemeris type");
  t.element_number = a.integer(65, 68, "element set number", true);
  // line 2
  b.expect(2, ' ', "after the line number");
  if (satelliteNumber(b) != t.satellite_number)
    b.fail(3, "satellite number " + Line::trimmed(b.field(3, 7)) + " is not line 1's (" + t.satellite_number + ")");
  b.expect(8, ' ', "after the satellite number");
  b.angle(9, 16, "inclination", 180.0, t.i_deg);
  b.expect(17, ' ', "after the inclination");
  b.angle(18, 25, "right ascension of the node", 360.0, t.raan_deg);
  b.expect(26, ' ', "after the right ascension of the node");
  std::string ecc = b.field(27, 33);
  for (char& c : ecc) {
    if (c == ' ') c = '0';
    if (!std::isdigit(static_cast<unsigned char>(c)))
      b.fail(27, "eccentricity (columns 27-33) '" + b.field(27, 33) + "' must be 7 digits (an assumed leading decimal point)");
  }
  t.e = std::atof(("0." + ecc).c_str());
  b.expect(34, ' ', "after the eccentricity");
  b.angle(35, 42, "argument of perigee", 360.0, t.argp_deg);
  b.expect(43, ' ', "after the argument of perigee");
  b.angle(44, 51, "mean anomaly", 360.0, t.mean_anomaly_deg);
  b.expect(52, ' ', "after the mean anomaly");
  t.n_rev_day = b.number(53, 63, "mean motion");
  if (!(t.n_rev_day > 0.0)) b.fail(53, "mean motion " + Line::trimmed(b.field(53, 63)) + " rev/day must be positive");
  if (t.n_rev_day > 20.0)
    b.fail(53, "mean motion " + Line::trimmed(b.field(53, 63)) + " rev/day is beyond 20 (a period under 72 min: below the Earth's surface)");
  t.revolution_number = b.integer(64, 68, "revolution number", true);
  return t;
}

JulianDate2 tleEpochUtc(const Tle& tle) {
  double djm0 = 0.0, djm = 0.0;
  eraCal2jd(tle.epoch_year, 1, 1, &djm0, &djm);  // JD of Jan 1 0h = djm0 + djm
  JulianDate2 jd;
  jd.jd2 = (djm0 - jd.jd1) + djm + (tle.epoch_day - 1.0);
  return jd;
}

Sgp4Elements sgp4Elements(const Tle& tle) {
  constexpr double deg = kTwoPi / 360.0;
  // sgp4init's epoch as twoline2rv forms it: the Julian date of the day's 0h plus the day
  // fraction, rounded as one double (4.7e-10 d steps), then less 2433281.5. The lunisolar terms of
  // SDP4 read it (dscom's `day`): WIND (23333, e = 0.97) moves 4 mm with the exact value.
  // Propagation times are counted from the exact epoch (tleEpochUtc), as python3-sgp4's
  // sgp4(jd, fr) counts them from jdsatepoch + jdsatepochF.
  double djm0 = 0.0, djm = 0.0;
  eraCal2jd(tle.epoch_year, 1, 1, &djm0, &djm);
  const double whole_day = std::floor(tle.epoch_day);
  const double jd0h = djm0 + djm + (whole_day - 1.0);
  Sgp4Elements e;
  e.epoch_days_1950 = (jd0h + (tle.epoch_day - whole_day)) - 2433281.5;
  e.bstar_per_er = tle.bstar_per_er;
  e.e = tle.e;
  e.i_rad = tle.i_deg * deg;
  e.raan_rad = tle.raan_deg * deg;
  e.argp_rad = tle.argp_deg * deg;
  e.mean_anomaly_rad = tle.mean_anomaly_deg * deg;
  e.n_kozai_rad_min = tle.n_rev_day / (1440.0 / kTwoPi);  // xpdotp = 1440 / (2 pi)
  return e;
}

}  // namespace vizir
