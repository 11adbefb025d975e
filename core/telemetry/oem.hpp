// CCSDS Orbit Ephemeris Message (ODM 502.0-B-2 and -B-3; versions 1.0, 2.0, 3.0), KVN or NDM/XML
// (ccsds_message.hpp: one structure, one interpreter here).
// Data lines "EPOCH X Y Z X_DOT Y_DOT Z_DOT [X_DDOT Y_DDOT Z_DDOT]" in km, km/s (km/s^2; the
// accelerations are read and not used). REF_FRAME: any of core/frames/celestial_frames.hpp
// (GCRF/ICRF as they are; EME2000/J2000 through the frame bias; MOD, TOD, TEME of the sample's
// date, or of REF_FRAME_EPOCH when given; ITRF* as ECEF through the Earth's rotation,
// core/frames/eci_ecef.hpp), all turned into GCRF. CENTER_NAME must be EARTH; TIME_SYSTEM UTC,
// TAI, TT or GPS, the same in every segment. Mandatory metadata: OBJECT_NAME, OBJECT_ID,
// CENTER_NAME, REF_FRAME, TIME_SYSTEM, START_TIME, STOP_TIME.
// Covariance blocks (§5.2.5): EPOCH, optional COV_REF_FRAME (default REF_FRAME; also RTN/RIC,
// oriented by the state at that epoch), six rows of the lower triangle, row i holding i + 1
// numbers (km^2, km^2/s, km^2/s^2): kept in Telemetry::covariances in GCRF and SI.
// Unknown keywords, unsupported values and malformed lines are InputErrors naming the line.
#pragma once

#include <string>
#include <vector>

#include "core/frames/state.hpp"
#include "core/telemetry/ccsds_kvn.hpp"
#include "core/telemetry/ccsds_message.hpp"
#include "core/telemetry/telemetry.hpp"

namespace vizir {

/// The OEM file at `path`, KVN or XML (told apart by its first character '<').
Telemetry readOem(const std::string& path, const CcsdsReadOptions& options = {});

/// An OEM already in the shared structure.
Telemetry oemTelemetry(const CcsdsMessage& message, const CcsdsReadOptions& options = {});

struct OemState {
  double t_s = 0.0;
  StateEci state;
};

/// OEM 2.0 text: one segment, CENTER_NAME EARTH, REF_FRAME GCRF, TIME_SYSTEM UTC, epochs to the
/// nanosecond, km and km/s with %.17g.
std::string oemText(const std::vector<OemState>& states, const JulianDate2& epoch_utc,
                    const std::string& object_name);

}  // namespace vizir
