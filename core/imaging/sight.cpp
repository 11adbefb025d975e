#include "core/imaging/sight.hpp"

namespace vizir {

std::optional<GroundSight> sightAt(const Ellipsoid& earth, const CameraPose& pose,
                                   const FocalPoint& fp, double focal_length_m, double height_m) {
  const Eigen::Vector3d dir_ecef =
      pose.R_cam_from_ecef.transpose() * sightDirectionCam(fp, focal_length_m);
  const RayIntersection ri = intersectRay(earth, pose.r_ecef_m, dir_ecef, height_m);
  if (ri.hit != RayHit::Hit) return std::nullopt;
  GroundSight s;
  s.point_ecef_m = ri.point_ecef_m;
  s.p_cam_m = pose.R_cam_from_ecef * (ri.point_ecef_m - pose.r_ecef_m);
  s.range_m = ri.range_m;
  return s;
}

ImageVelocityLinear imvLinear(const CameraPose& pose, const GroundSight& sight,
                              double focal_length_m) {
  // The ground point is fixed in ECEF: the camera moves relative to it at v_ecef.
  return imageVelocityLinear(sight.p_cam_m, pose.R_cam_from_ecef * pose.v_ecef_m_s,
                             focal_length_m);
}

std::optional<ImageVelocity> imvAt(const Ellipsoid& earth, const CameraPose& pose,
                                   const FocalPoint& fp, double focal_length_m, double height_m) {
  const auto s = sightAt(earth, pose, fp, focal_length_m, height_m);
  if (!s) return std::nullopt;
  return imvLinear(pose, *s, focal_length_m).at(pose.w_cam_ecef_rad_s);
}

}  // namespace vizir
