// Two-line element sets (the NORAD/Space-Track TLE format, as VCHK (AIAA 2006-6753) §"TLE
// format" and its twoline2rv read it): fixed columns, assumed decimal points, a mod-10 checksum
// in column 69 (digits count their value, '-' counts 1, everything else 0).
// parseTle checks every field it reads and says where a line is wrong (line 1 or 2, the column
// of the field, what is wrong): TleError.
#pragma once

#include <string>

#include "core/orbit/sgp4.hpp"
#include "core/time/utc_time.hpp"
#include "core/util/errors.hpp"

namespace vizir {

struct Tle {
  std::string satellite_number;  ///< columns 3-7 as written (5 digits, or Alpha-5: a letter first)
  char classification = 'U';
  std::string international_designator;  ///< may be blank
  int epoch_year = 2000;                 ///< four digits (two-digit years: 57-99 -> 19xx, 00-56 -> 20xx)
  double epoch_day = 1.0;                ///< day of the year and its fraction, 1.0 = Jan 1 0h UTC
  double ndot_rev_day2 = 0.0;            ///< first derivative of the mean motion / 2 (unused by SGP4)
  double nddot_rev_day3 = 0.0;           ///< second derivative / 6 (unused by SGP4)
  double bstar_per_er = 0.0;             ///< B*, 1 / Earth radii
  int element_number = 0;
  double i_deg = 0.0, raan_deg = 0.0, e = 0.0, argp_deg = 0.0, mean_anomaly_deg = 0.0;
  double n_rev_day = 0.0;                ///< mean motion (Kozai), revolutions a day
  int revolution_number = 0;
};

/// A line of a TLE that does not read: line 1 or 2, the 1-based column where the problem is,
/// and what is wrong (without the place: what() is "line L, column C: problem").
class TleError : public InputError {
 public:
  TleError(int line, int column, const std::string& problem);
  int line() const { return line_; }
  int column() const { return column_; }
  const std::string& problem() const { return problem_; }

 private:
  int line_, column_;
  std::string problem_;
};

struct TleParseOptions {
  /// Column 69 must hold the line's checksum. Off only to read files that are known to break it
  /// (the verification set's cases 33333-33335).
  bool check_checksum = true;
};

/// Reads both lines (exactly 69 characters each; a trailing CR or blanks are not allowed to
/// hide a short line). Throws TleError.
Tle parseTle(const std::string& line1, const std::string& line2, const TleParseOptions& options = {});

/// The mod-10 checksum of columns 1-68.
int tleChecksum(const std::string& line);

/// The epoch as a UTC two-part Julian date (jd1 = 2451545.0).
JulianDate2 tleEpochUtc(const Tle& tle);

/// The elements in SGP4's units (radians, rad/min, days since 1950 Jan 0).
Sgp4Elements sgp4Elements(const Tle& tle);

}  // namespace vizir
