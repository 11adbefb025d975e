#include "core/imaging/image_motion.hpp"

#include <Eigen/Geometry>

namespace vizir {

FocalPoint projectToFocalPlane(const Eigen::Vector3d& p_cam_m, double focal_length_m) {
  return {-focal_length_m * p_cam_m.x() / p_cam_m.z(), -focal_length_m * p_cam_m.y() / p_cam_m.z()};
}

Eigen::Vector3d sightDirectionCam(const FocalPoint& fp, double focal_length_m) {
  return Eigen::Vector3d(-fp.x_m / focal_length_m, -fp.z_m / focal_length_m, 1.0).normalized();
}

ImageVelocityLinear imageVelocityLinear(const Eigen::Vector3d& p_cam_m,
                                        const Eigen::Vector3d& u_cam_m_s, double focal_length_m) {
  const double f = focal_length_m;
  const double depth = p_cam_m.z();
  const FocalPoint fp = projectToFocalPlane(p_cam_m, f);
  const double x = fp.x_m, z = fp.z_m;
  ImageVelocityLinear r;
  r.at_zero_rate.vx_m_s = f / depth * (u_cam_m_s.x() + x / f * u_cam_m_s.z());
  r.at_zero_rate.vz_m_s = f / depth * (u_cam_m_s.y() + z / f * u_cam_m_s.z());
  r.dvx_dw_m = Eigen::Vector3d(-x * z / f, f + x * x / f, z);
  r.dvz_dw_m = Eigen::Vector3d(-(f + z * z / f), x * z / f, -x);
  return r;
}

ImageVelocity imageVelocity(const Eigen::Vector3d& p_cam_m, const Eigen::Vector3d& u_cam_m_s,
                            const Eigen::Vector3d& w_cam_rad_s, double focal_length_m) {
  return imageVelocityLinear(p_cam_m, u_cam_m_s, focal_length_m).at(w_cam_rad_s);
}

ImageVelocity seedImageVelocity(const FocalPoint& fp, double range_m, double w_xp, double w_yp,
                                double w_zp, double w_t, double w_k, double w_p,
                                double focal_length_m) {
  const double f = focal_length_m, x = fp.x_m, z = fp.z_m, d = range_m;
  return {f / d * (w_xp - x / f * w_yp) + (f + x * x / f) * w_t - z * w_p - x * z / f * w_k,
          f / d * (w_zp - z / f * w_yp) - (f + z * z / f) * w_k + x * w_p + x * z / f * w_t};
}

}  // namespace vizir
