#include "core/telemetry/attitude_frame.hpp"

#include <vector>

#include "core/telemetry/ccsds_kvn.hpp"

namespace vizir {
namespace {

const char* kSupported =
    "supported: SC_BODY_n (the spacecraft body) and INSTRUMENT_1 (the camera, through the "
    "scenario's camera.mount_quat_cam_from_body)";

std::string named(const TelemetryAttitudeFrame& f) { return f.keyword + " = " + f.name; }

/// The frames the samples use, checked in file order; true where the frame is the camera.
std::vector<bool> checkFrames(const Telemetry& tm, bool have_mount, const std::string& hint) {
  std::vector<bool> used(tm.attitude_frames.size(), false), camera(tm.attitude_frames.size(), false);
  for (const TelemetrySample& s : tm.samples)
    if (s.has_attitude && s.attitude_frame >= 0) used.at(static_cast<size_t>(s.attitude_frame)) = true;
  for (size_t i = 0; i < tm.attitude_frames.size(); ++i) {
    if (!used[i]) continue;
    const TelemetryAttitudeFrame& f = tm.attitude_frames[i];
    switch (attitudeFrameKind(f.name)) {
      case AttitudeFrameKind::Body:
        break;
      case AttitudeFrameKind::Camera:
        if (!have_mount)
          kvnError(f.file, f.line, named(f) + " is the camera: its attitude becomes the spacecraft body's "
                                              "only through the scenario's camera.mount_quat_cam_from_body; " + hint, DiagnosticCode::UnknownName);
        camera[i] = true;
        break;
      case AttitudeFrameKind::Unsupported:
        kvnError(f.file, f.line, named(f) + ": unsupported attitude frame (" + kSupported + ")", DiagnosticCode::UnknownName);
    }
  }
  return camera;
}

}  // namespace

AttitudeFrameKind attitudeFrameKind(const std::string& name) {
  const std::string u = upper(name);
  if (u.rfind("SC_BODY", 0) == 0) return AttitudeFrameKind::Body;
  if (u == "INSTRUMENT_1") return AttitudeFrameKind::Camera;
  return AttitudeFrameKind::Unsupported;
}

Telemetry attitudeToBody(Telemetry tm, const std::optional<Eigen::Quaterniond>& q_cam_from_body,
                         const std::string& scenario_hint) {
  const std::vector<bool> camera = checkFrames(tm, q_cam_from_body.has_value(), scenario_hint);
  const Eigen::Quaterniond q_body_from_cam =
      q_cam_from_body ? q_cam_from_body->normalized().conjugate() : Eigen::Quaterniond::Identity();
  for (TelemetrySample& s : tm.samples) {
    if (s.has_attitude && s.attitude_frame >= 0 && camera[static_cast<size_t>(s.attitude_frame)])
      s.q_body_from_eci = q_body_from_cam * s.q_body_from_eci;  // q_cam_from_body^-1 (x) q_cam_from_eci
    s.attitude_frame = -1;
  }
  tm.attitude_frames.clear();
  return tm;
}

void requireBodyAttitude(const Telemetry& tm) {
  checkFrames(tm, false, "convert it with the scenario's mount first (attitudeToBody)");
}

}  // namespace vizir
