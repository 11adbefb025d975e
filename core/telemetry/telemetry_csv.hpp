// The telemetry CSV of doc/formats.md §5.1: a header row; `t_s` (seconds from the epoch) or
// `time_utc` (ISO 8601); the position block r_eci_{x,y,z}_m [+ v_eci_{x,y,z}_m_s]; the attitude
// block q_body_from_eci_{w,x,y,z}; optional panel_angle_deg. Either block may be absent from
// the file, and a row may leave a block's fields empty (no sample of that block there). Unknown
// columns are ignored (other tools add their own). A field that is not a number is an InputError
// naming the line and the column; "nan" is read and reported later by the replay's checks.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "core/telemetry/telemetry.hpp"

namespace vizir {

/// How the rows are read: in blocks of whole lines parsed on `threads` threads (<= 0: every
/// core) and joined in file order (line_blocks.hpp): the same samples, and the same first error
/// at the same file:line, as one thread reading row after row.
struct CsvReading {
  int threads = 0;
  std::size_t block_bytes = std::size_t{1} << 20;
};

/// `epoch_utc`: a scenario's epoch (needed to place `t_s` times on the calendar, optional);
/// with `time_utc` times and no epoch, the first row's time becomes the epoch.
Telemetry readTelemetryCsv(const std::string& path,
                           const std::optional<JulianDate2>& epoch_utc = std::nullopt,
                           const CsvReading& reading = {});

/// The CSV text of `tm` (t_s, time_utc when the epoch is known, then the blocks present in any
/// sample), %.17g numbers, empty fields where a sample lacks a block.
std::string telemetryCsvText(const Telemetry& tm);

}  // namespace vizir
