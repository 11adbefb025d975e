// CCSDS Orbit Ephemeris Message, KVN form (ODM 502.0-B-2; versions 1.0, 2.0, 3.0 read).
// Data lines "EPOCH X Y Z X_DOT Y_DOT Z_DOT [X_DDOT Y_DDOT Z_DDOT]" in km, km/s (km/s^2; the
// accelerations are read and not used). Covariance blocks are skipped. REF_FRAME EME2000, ICRF,
// GCRF (and J2000, a common alias of EME2000) are taken as ECI; ITRF* as ECEF, converted to ECI
// (core/frames/eci_ecef.hpp). CENTER_NAME must be EARTH; TIME_SYSTEM UTC, TAI, TT or GPS.
// Unknown keywords, unsupported values and malformed lines are InputErrors naming the line.
#pragma once

#include <string>
#include <vector>

#include "core/frames/state.hpp"
#include "core/telemetry/ccsds_kvn.hpp"
#include "core/telemetry/telemetry.hpp"

namespace vizir {

Telemetry readOem(const std::string& path, const CcsdsReadOptions& options = {});

struct OemState {
  double t_s = 0.0;
  StateEci state;
};

/// OEM 2.0 text: one segment, CENTER_NAME EARTH, REF_FRAME GCRF, TIME_SYSTEM UTC, epochs to the
/// nanosecond, km and km/s with %.17g.
std::string oemText(const std::vector<OemState>& states, const JulianDate2& epoch_utc,
                    const std::string& object_name);

}  // namespace vizir
