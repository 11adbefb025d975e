// CCSDS Attitude Ephemeris Message, KVN form (ADM 504.0-B-1; versions 1.0, 2.0, 3.0 read).
//
// Quaternion convention (ADM annex, as Orekit reads it): with ATTITUDE_DIR = A2B the file's
// quaternion Q = (QC; Q1, Q2, Q3) is the rotation that takes frame A onto frame B, so vector
// coordinates transform as v_B = R(Q)^T v_A: in this project's terms q_B_from_A = conj(Q)
// (interfaces.md: v_to = R(q_to_from) v_from). B2A swaps the roles. QUATERNION_TYPE FIRST puts
// the scalar first, LAST last. One of REF_FRAME_A / REF_FRAME_B must be ECI (EME2000, ICRF,
// GCRF) or ITRF (converted with the Earth's rotation), the other a body frame (SC_BODY_n,
// INSTRUMENT_n, SENSOR_n, STAR_TRACKER_n, GYRO_n): the result is q_body_from_eci of that body.
// ATTITUDE_TYPE QUATERNION, QUATERNION/DERIVATIVE (derivative columns read, not used),
// QUATERNION/RATE and QUATERNION/ANGVEL (rates read, not used); others are refused.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "core/telemetry/ccsds_kvn.hpp"
#include "core/telemetry/telemetry.hpp"

namespace vizir {

Telemetry readAem(const std::string& path, const CcsdsReadOptions& options = {});

struct AemAttitude {
  double t_s = 0.0;
  Eigen::Quaterniond q_frame_from_eci;  ///< the body (REF_FRAME_B) from ECI
};

/// AEM 1.0 text, one segment (metadata + data block) per element of `segments` (e.g. one per
/// route, so that no reader interpolates across the slews): REF_FRAME_A = GCRF, REF_FRAME_B = `body_frame` (e.g. SC_BODY_1, INSTRUMENT_1),
/// ATTITUDE_DIR A2B, QUATERNION_TYPE FIRST, TIME_SYSTEM UTC, CENTER_NAME EARTH, %.17g values.
/// `comment` (may be empty) says what the body frame is.
std::string aemText(const std::vector<std::vector<AemAttitude>>& segments, const JulianDate2& epoch_utc,
                    const std::string& object_name, const std::string& body_frame,
                    const std::string& comment);

}  // namespace vizir
