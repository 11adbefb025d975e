// Shared pieces of the CCSDS KVN readers (ODM 502.0-B-2 for OEM, ADM 504.0-B-1 for AEM):
// the file as numbered "KEY = value" or data lines, strict numbers, and the metadata checks
// both messages share (centre body, time system, frames). Every error is an InputError
// "FILE:LINE: KEYWORD ...".
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/telemetry/telemetry_time.hpp"
#include "core/time/utc_time.hpp"

namespace vizir {

struct CcsdsReadOptions {
  /// The epoch t_s counts from (a scenario's); absent: the first data line's instant.
  std::optional<JulianDate2> epoch_utc;
  /// Read files centred on another body (their states are then NOT Earth-centred: for
  /// inspection only, never for replay).
  bool allow_any_center = false;
};

struct KvnLine {
  int number = 0;
  std::string text;        ///< trimmed
  std::string key, value;  ///< when the line is "KEY = value"
  bool keyValue() const { return !key.empty(); }
};

/// Non-empty lines of the file; InputError when it cannot be read.
std::vector<KvnLine> readKvnLines(const std::string& path);
std::vector<std::string> splitWords(const std::string& text);
std::string upper(std::string s);

/// InputError "path:line: message".
[[noreturn]] void kvnError(const std::string& path, int line, const std::string& message);

/// Strict number (the whole word); names the line when malformed. "nan" parses (NaN).
double kvnNumber(const std::string& path, int line, const std::string& word);

/// Frame classes of interfaces.md: EME2000 / ICRF / GCRF (and the common alias J2000) are ECI,
/// ITRF* is ECEF, SC_BODY_n, INSTRUMENT_n, SENSOR_n, STAR_TRACKER_n, GYRO_n are a body frame.
enum class FrameClass { Eci, Ecef, Body, Unsupported };
FrameClass classifyFrame(const std::string& name);

/// Checks the version keyword's value (1.0, 2.0, 3.0) and CENTER_NAME (EARTH) and TIME_SYSTEM.
void checkVersion(const std::string& path, const KvnLine& l);
void checkCenter(const std::string& path, const KvnLine& l, const CcsdsReadOptions& o);
TimeSystem checkTimeSystem(const std::string& path, const KvnLine& l);

/// Epoch word of a data line in `scale`, as TAI; names the line when malformed.
JulianDate2 kvnEpoch(const std::string& path, int line, const std::string& word, TimeSystem scale);

}  // namespace vizir
