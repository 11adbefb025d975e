#include "ui/render/camera_setup.hpp"

#include <Eigen/Geometry>
#include <cmath>

#include "core/math/angles.hpp"

namespace vizir::render {
namespace {
Eigen::Vector3d eigen(const std::array<double, 3>& v) { return {v[0], v[1], v[2]}; }
}  // namespace

CameraSetup cameraFor(const ViewSpec& view, const SceneState& s) {
  CameraSetup c;
  c.fov_deg = view.fov_deg;
  const Eigen::Vector3d r = s.sat_r_eci_m.normalized();
  const Eigen::Vector3d h = s.sat_r_eci_m.cross(s.sat_v_eci_m_s).normalized();  // orbit normal
  const Eigen::Vector3d along = h.cross(r);
  switch (view.kind) {
    case ViewKind::Orbit: {  // Earth-centred: behind the satellite's radius, raised off the plane
      const Eigen::AngleAxisd az(view.azimuth_deg * kDegToRad, h);
      const Eigen::Vector3d dir = az * (std::cos(view.elevation_deg * kDegToRad) * r +
                                        std::sin(view.elevation_deg * kDegToRad) * h);
      c.eye_m = dir * view.distance_m;
      c.centre_m = Eigen::Vector3d::Zero();
      // North up on the screen (the Earth's axis), unless looking along it: then the orbit normal.
      c.up = std::abs(dir.z()) < 0.98 ? Eigen::Vector3d::UnitZ() : h;
      c.near_m = std::max(1e4, view.distance_m - 2e7) * 0.5;
      break;
    }
    case ViewKind::Chase: {  // behind and above the satellite, looking at it
      const Eigen::AngleAxisd az(view.azimuth_deg * kDegToRad, r);
      const double d = view.distance_m;
      const Eigen::Vector3d back = az * (-std::cos(view.elevation_deg * kDegToRad) * along +
                                         std::sin(view.elevation_deg * kDegToRad) * r);
      c.eye_m = s.sat_r_eci_m + back * d;
      c.centre_m = s.sat_r_eci_m;
      c.up = r;
      c.near_m = d * 0.05;
      break;
    }
    case ViewKind::Sensor: {  // through the camera: +Z boresight, image +X up on the screen
      const Eigen::Matrix3d R_eci_from_cam = s.q_cam_from_eci.conjugate().toRotationMatrix();
      c.eye_m = s.sat_r_eci_m;
      c.centre_m = s.sat_r_eci_m + R_eci_from_cam.col(2) * 1e6;
      c.up = R_eci_from_cam.col(0);
      c.fov_deg = view.sensor_fov_deg;
      c.near_m = 1e4;
      break;
    }
    case ViewKind::Free:
      c.eye_m = eigen(view.free_eye_eci_m);
      c.centre_m = eigen(view.free_centre_eci_m);
      c.up = eigen(view.free_up_eci);
      c.near_m = 1e4;
      break;
  }
  c.far_m = c.eye_m.norm() + 4e8;
  return c;
}

double CameraSetup::verticalFov_deg(double aspect) const {
  if (aspect >= 1.0) return fov_deg;
  return 2.0 * std::atan(std::tan(0.5 * fov_deg * kDegToRad) / aspect) / kDegToRad;
}

std::optional<Eigen::Vector2d> CameraSetup::project(const Eigen::Vector3d& p, int width,
                                                    int height) const {
  const Eigen::Vector3d f = (centre_m - eye_m).normalized();
  const Eigen::Vector3d right = f.cross(up).normalized();
  const Eigen::Vector3d u = right.cross(f);
  const Eigen::Vector3d d = p - eye_m;
  const double depth = d.dot(f);
  if (depth <= 0) return std::nullopt;
  const double aspect = double(width) / height;
  const double t = std::tan(0.5 * verticalFov_deg(aspect) * kDegToRad);
  const double ndc_x = d.dot(right) / depth / (t * aspect), ndc_y = d.dot(u) / depth / t;
  return Eigen::Vector2d(0.5 * (ndc_x + 1.0) * width, 0.5 * (1.0 - ndc_y) * height);
}

}  // namespace vizir::render
