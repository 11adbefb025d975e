// Which frame a telemetry attitude is of, and turning it into the spacecraft body's
// (doc/formats.md §5.3: an unsupported frame is a clear error, never a silent guess).
//   CSV telemetry and AEM SC_BODY_n: the spacecraft body, as read.
//   AEM INSTRUMENT_1: the camera (what `guidance`/`simulate --format aem` write), turned into
//     the body through the scenario's mount (core/simulation/plan_reference.hpp):
//       q_body_from_eci = q_cam_from_body^-1 (x) q_cam_from_eci.
//     The telemetry keeps no rates (an AEM's rate columns are read, not used), so there is no
//     rate to rotate; the replay derives the body rates from the converted attitudes.
//   Any other body frame (INSTRUMENT_2.., SENSOR_n, STAR_TRACKER_n, GYRO_n): refused, naming the
//     file, the line and the keyword (REF_FRAME_A / REF_FRAME_B).
#pragma once

#include <optional>
#include <string>

#include <Eigen/Geometry>

#include "core/telemetry/telemetry.hpp"

namespace vizir {

enum class AttitudeFrameKind { Body, Camera, Unsupported };

/// SC_BODY_n (and SC_BODY) the body, INSTRUMENT_1 the camera, the rest unsupported.
AttitudeFrameKind attitudeFrameKind(const std::string& name);

/// Every attitude of `tm` as the spacecraft body's (attitude_frame = -1 and no frames left
/// after). `q_cam_from_body`: the scenario's camera.mount_quat_cam_from_body, absent without a
/// scenario; `scenario_hint` ends the message when a camera attitude needs one (e.g. "give
/// --scenario S"). InputError "FILE:LINE: REF_FRAME_B = ...: ..." for an unsupported frame, or a
/// camera frame without a mount.
Telemetry attitudeToBody(Telemetry tm, const std::optional<Eigen::Quaterniond>& q_cam_from_body,
                         const std::string& scenario_hint = "give the scenario (--scenario S)");

/// InputError (as attitudeToBody without a mount) unless every attitude of `tm` is already the
/// body's (CSV, SC_BODY_n): the replay's guard against an unconverted camera attitude.
void requireBodyAttitude(const Telemetry& tm);

}  // namespace vizir
