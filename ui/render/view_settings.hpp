// The views of the animation and their camera: pure geometry (Eigen), shared by the Qt 3D
// adapter, the interactive widget and the pixel tests (project() gives a point's pixel).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

#include "ui/render/scene_state.hpp"

namespace vizir::render {

enum class ViewKind { Orbit, Chase, Sensor, Free };

std::optional<ViewKind> viewKindFromString(const std::string& s);
const char* toString(ViewKind v);

/// A view's camera parameters (part of the mission's view settings).
struct ViewSettings {
  ViewKind kind = ViewKind::Orbit;
  double distance_m = 2.2e7;       ///< orbit: from the Earth's centre; chase: from the satellite
  double azimuth_deg = 0.0;        ///< orbit/chase: turn about the up axis
  double elevation_deg = 20.0;     ///< orbit/chase: above the orbit plane / behind-and-above
  double fov_deg = 40.0;           ///< across the picture's narrower side (CameraSetup)
  double satellite_scale_m = 3e5;  ///< size the satellite model is drawn at (not to scale)
  Eigen::Vector3d free_eye_eci_m = Eigen::Vector3d(3e7, 0, 0);  ///< free view
  Eigen::Vector3d free_centre_eci_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d free_up_eci = Eigen::Vector3d::UnitZ();
  double sensor_fov_deg = 3.0;     ///< the sensor view's field, as fov_deg (covers the arrays)
};

struct CameraSetup {
  Eigen::Vector3d eye_m, centre_m, up;
  /// The field of view across the picture's narrower side: vertical in a landscape picture,
  /// horizontal in a portrait one (a narrow dock), so what fits one fits the other.
  double fov_deg = 40.0, near_m = 1e4, far_m = 3e8;
  /// The vertical field of view of a picture of width / height `aspect`.
  double verticalFov_deg(double aspect) const;
  /// Pixel (x right, y down, origin at the top left corner) of a world point, or nullopt when
  /// behind the camera.
  std::optional<Eigen::Vector2d> project(const Eigen::Vector3d& p_eci_m, int width,
                                         int height) const;
};

CameraSetup cameraFor(const ViewSettings& view, const SceneState& scene);

}  // namespace vizir::render
