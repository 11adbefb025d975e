// A view's camera (the mission's ViewSpec, core/mission/view_spec.hpp) placed in the scene: pure
// geometry (Eigen), shared by the Qt 3D adapter, the interactive widget and the pixel tests
// (project() gives a point's pixel).
#pragma once

#include <Eigen/Core>
#include <optional>

#include "core/mission/view_spec.hpp"
#include "ui/render/scene_state.hpp"

namespace vizir::render {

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

CameraSetup cameraFor(const ViewSpec& view, const SceneState& scene);

}  // namespace vizir::render
