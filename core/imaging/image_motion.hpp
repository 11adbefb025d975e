// Exact image-motion velocity (IMV) of a ground point in the focal plane.
//
// Camera frame (doc/formats.md §1.3): +Z boresight toward the scene, +X along the detector columns
// (the image should move along +X at V*), +Y = Z x X along the rows. A point P_cam (P_Z > 0) is
// imaged at x = -f P_X / P_Z, z = -f P_Y / P_Z (inverted pinhole, seed 002 eq 3.4 with the
// seed's y axis = -Z). Differentiating with dP/dt = -w x P - u, where w is the camera's angular
// velocity relative to the frame in which the ground point is fixed (ECEF) and u the camera's
// velocity relative to that point, both in camera axes, gives, exactly (no cos(delta) = 1):
//   Vx = f/P_Z (u_x + x/f u_z) - (x z / f) w_x + (f + x^2/f) w_y + z w_z
//   Vz = f/P_Z (u_y + z/f u_z) - (f + z^2/f) w_x + (x z / f) w_y - x w_z
// which is seed 002 eqs 3.10-3.11 with D -> P_Z (the depth, not the slant range), W_xp = u_x,
// W_yp = -u_z, W_zp = u_y and (w_T, w_K, w_P) = (w_y, w_x, -w_z).
#pragma once

#include <Eigen/Core>

namespace vizir {

/// Focal-plane position, metres (x along columns, z along rows).
struct FocalPoint {
  double x_m = 0.0;
  double z_m = 0.0;
};

/// Image velocity in the focal plane, m/s: vx longitudinal (along columns), vz transverse.
struct ImageVelocity {
  double vx_m_s = 0.0;
  double vz_m_s = 0.0;
};

/// IMV as an affine function of the camera rate: V = V0 + G w. The guidance laws solve their
/// conditions (002 eqs 4.5, 5.2) as linear systems in w with this.
struct ImageVelocityLinear {
  ImageVelocity at_zero_rate;  ///< the part due to the camera's translation, V0
  Eigen::Vector3d dvx_dw_m;    ///< dVx/dw, metres (per rad/s)
  Eigen::Vector3d dvz_dw_m;
  ImageVelocity at(const Eigen::Vector3d& w_cam_rad_s) const {
    return {at_zero_rate.vx_m_s + dvx_dw_m.dot(w_cam_rad_s),
            at_zero_rate.vz_m_s + dvz_dw_m.dot(w_cam_rad_s)};
  }
};

/// Focal point at which a camera-frame point is imaged (requires p_cam_m.z() > 0).
FocalPoint projectToFocalPlane(const Eigen::Vector3d& p_cam_m, double focal_length_m);

/// Unit direction, camera axes, of the ray seen at a focal point.
Eigen::Vector3d sightDirectionCam(const FocalPoint& fp, double focal_length_m);

/// Exact IMV decomposition for the ground point at p_cam_m (camera -> point, camera axes),
/// with the camera moving at u_cam_m_s relative to the point (camera axes).
ImageVelocityLinear imageVelocityLinear(const Eigen::Vector3d& p_cam_m,
                                        const Eigen::Vector3d& u_cam_m_s, double focal_length_m);

/// Exact IMV with the camera turning at w_cam_rad_s relative to the ground frame.
ImageVelocity imageVelocity(const Eigen::Vector3d& p_cam_m, const Eigen::Vector3d& u_cam_m_s,
                            const Eigen::Vector3d& w_cam_rad_s, double focal_length_m);

/// Seed 002 eqs 3.10-3.11 as printed (cos(delta) = 1, D the slant range), in the seed's
/// variables: W in program axes (W_xp, W_yp, W_zp), rates (w_T, w_K, w_P). A cross-check only.
ImageVelocity seedImageVelocity(const FocalPoint& fp, double range_m, double w_xp, double w_yp,
                                double w_zp, double w_t, double w_k, double w_p,
                                double focal_length_m);

}  // namespace vizir
