// Shared pieces of the CCSDS readers (ODM 502.0-B-2 for OEM, ADM 504.0-B-1/-B-2 for AEM):
// the file as numbered "KEY = value" or data lines, strict numbers, and the metadata checks
// both messages share (centre body, time system, frames). Every error is an InputError
// "FILE:LINE: KEYWORD ...".
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/telemetry/ccsds_message.hpp"
#include "core/telemetry/telemetry_time.hpp"
#include "core/time/utc_time.hpp"
#include "core/util/diagnostic.hpp"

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
/// Non-empty lines of a text (lines numbered from 1).
std::vector<KvnLine> kvnLinesOf(const std::string& text);
std::vector<std::string> splitWords(const std::string& text);
std::string upper(std::string s);
/// The text without leading and trailing blanks (spaces, tabs, CR, LF).
std::string trim(const std::string& s);

/// FileError "path:line: message" (core/util/diagnostic.hpp: the code, the line and the keyword
/// as data).
[[noreturn]] void kvnError(const std::string& path, int line, const std::string& message,
                           DiagnosticCode code = DiagnosticCode::Rule);

/// Strict number (the whole word); names the line when malformed. "nan" parses (NaN).
double kvnNumber(const std::string& path, int line, const std::string& word);
/// The same for a named field (a data column): "FIELD = 'word': not a number".
double kvnNumber(const std::string& path, int line, const std::string& field, const std::string& word);

/// Frame classes of doc/formats.md §5.4: the celestial frames of core/frames/celestial_frames.hpp
/// (GCRF, ICRF, EME2000, J2000, MOD, TOD, TEME) are ECI (each converted to GCRF), ITRF* and GTOD
/// are ECEF; the spacecraft frames of ADM annex A (SC_BODY_n, INSTRUMENT_n, SENSOR_n,
/// STAR_TRACKER_n / STARTRACKER_n, GYRO_n, IMU_FRAME_n, ACC_n, AST_n, CSS_n, DSS_n, ESA_n, MTA_n,
/// RW_n, SA_n, TAM_n, ACTUATOR_n) are a body frame.
enum class FrameClass { Eci, Ecef, Body, Unsupported };
FrameClass classifyFrame(const std::string& name);

/// Checks the version keyword's value (1.0, 2.0, 3.0) and CENTER_NAME (EARTH) and TIME_SYSTEM.
void checkVersion(const std::string& path, const KvnLine& l);
void checkCenter(const std::string& path, const KvnLine& l, const CcsdsReadOptions& o);
TimeSystem checkTimeSystem(const std::string& path, const KvnLine& l);

/// Epoch word of a data line in `scale`, as TAI; names the line when malformed.
JulianDate2 kvnEpoch(const std::string& path, int line, const std::string& word, TimeSystem scale);
/// The same, exactly (telemetry_time.hpp).
TaiInstant kvnInstant(const std::string& path, int line, const std::string& word, TimeSystem scale);

/// The time base of one message's samples: t_s counts from options.epoch_utc (to its
/// nanosecond), or else from the first epoch read, exactly.
class CcsdsTimeBase {
 public:
  explicit CcsdsTimeBase(const CcsdsReadOptions& o);
  double seconds(const TaiInstant& t);
  std::optional<JulianDate2> epochUtc() const;

 private:
  std::optional<TaiInstant> epoch_;
};

/// Checks of a message shared by the OEM and AEM interpreters: the version line; the header's
/// keywords (CREATION_DATE, ORIGINATOR, CLASSIFICATION, MESSAGE_ID); a segment's mandatory
/// keyword; its TIME_SYSTEM, supported and the same in every segment (`first` keeps the first).
void checkMessageHeader(const CcsdsMessage& m);
const CcsdsField& requireMeta(const CcsdsMessage& m, const CcsdsSegment& s, const std::string& key);
TimeSystem segmentTimeSystem(const CcsdsMessage& m, const CcsdsSegment& s, std::optional<CcsdsField>& first);

}  // namespace vizir
