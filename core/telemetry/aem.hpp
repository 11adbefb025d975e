// CCSDS Attitude Ephemeris Message, ADM 504.0-B-1 (version 1.0) and 504.0-B-2 (2.0), each as its
// blue book says, KVN or NDM/XML (ccsds_message.hpp: one structure, one interpreter here).
//
// Direction. Version 1: ATTITUDE_DIR (mandatory) A2B says the data rotate frame A into frame B,
// B2A the reverse. Version 2 has no ATTITUDE_DIR (refused): the data always rotate A into B.
// Quaternions (ADM annex, as Orekit reads them): the file's Q = (QC; Q1, Q2, Q3) rotating frame
// X into frame Y means v_Y = R(Q)^T v_X, i.e. in this project's terms (doc/formats.md §1.5:
// v_to = R(q_to_from) v_from) q_Y_from_X = conj(Q). Version 1 orders them by QUATERNION_TYPE
// (FIRST or LAST, mandatory for QUATERNION and QUATERNION/DERIVATIVE); version 2 puts the scalar
// last (QUATERNION_TYPE = LAST tolerated, FIRST refused); XML names the components.
// Euler angles (EULER_ROT_SEQ, "XYZ" or "123" form, no axis twice in a row), degrees:
// the frame transformation of the sequence, q_Y_from_X = q3(a3) q2(a2) q1(a1) with qi(a) the
// rotation of the axes by a about the sequence's i-th axis (v coordinates R_axis(-a)).
// Spin (SPIN, SPIN/NUTATION, SPIN/NUTATION_MOM): the body's Z is the spin axis at right
// ascension SPIN_ALPHA and declination SPIN_DELTA in the reference frame, turned by SPIN_ANGLE
// about it: the Euler sequence ZXZ with angles (alpha + 90, 90 - delta, spin angle) (ADM 504.0-B-2
// §4.3.5; nutation and momentum columns read, not used).
// Rates and derivatives (QUATERNION/DERIVATIVE, /RATE, /ANGVEL, EULER_ANGLE/RATE, /DERIVATIVE,
// /ANGVEL, SPIN_ANGLE_VEL) are read and checked as numbers, not used: the replay derives rates.
// Frames: one of REF_FRAME_A / REF_FRAME_B is celestial (core/frames/celestial_frames.hpp: GCRF,
// ICRF, EME2000/J2000 with the frame bias, MOD, TOD, TEME, GTOD, ITRF*), the other a spacecraft
// frame (ccsds_kvn.hpp); the result is q_body_from_eci (GCRF) of that spacecraft frame.
// Orbit-relative frames (LVLH, RTN, ...) are refused: an AEM does not carry the orbit.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "core/telemetry/ccsds_kvn.hpp"
#include "core/telemetry/ccsds_message.hpp"
#include "core/telemetry/telemetry.hpp"

namespace vizir {

/// The AEM file at `path`, KVN or XML (told apart by its first character '<').
Telemetry readAem(const std::string& path, const CcsdsReadOptions& options = {});

/// An AEM already in the shared structure.
Telemetry aemTelemetry(const CcsdsMessage& message, const CcsdsReadOptions& options = {});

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
