// replay.csv (doc/formats.md §4.8): t_s, time_utc, r_eci_*_m, v_eci_*_m_s,
// q_body_from_eci_*, w_body_eci_*_rad_s, gap. A block absent at t (in a gap, or not in the
// telemetry) leaves its fields empty; gap = 1 when t lies in a gap of a block the telemetry has.
// time_utc is empty when the telemetry has relative times and no epoch. Then ours: the orbital
// frame q_orbital_from_eci_{w,x,y,z} (TRIAD from r, v; empty without a position), the unit
// directions sun_eci_*, moon_eci_* (the Moon from the spacecraft), sun_orbital_*, moon_orbital_*
// (empty without a position or without an epoch).
#pragma once

#include <string>
#include <vector>

#include "core/io/csv_writer.hpp"
#include "core/telemetry/replay.hpp"
#include "core/time/time_scales.hpp"

namespace vizir {

const std::vector<std::string>& replayCsvColumns();
/// The sample's fields appended to `row` (one row object reused for a whole file).
void appendReplayCsvRow(CsvRow& row, const ReplaySample& s, const MissionClock* clock);

}  // namespace vizir
