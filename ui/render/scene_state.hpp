// What one frame of the animation shows, as plain data sampled from the results at time t:
// no Qt 3D, no GL. World axes are ECI (GCRF), lengths metres. Ground items are kept in ECEF
// and placed through R_eci_from_ecef, so they turn with the Earth.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace vizir::render {

struct Rgb {
  float r = 1, g = 1, b = 1;
};

struct GroundPolyline {
  std::vector<Eigen::Vector3d> points_ecef_m;
  Rgb colour;
  bool closed = false;
};

/// The swath swept so far by the reference array: one left/right ground pair per sample and
/// its smear (pixels over the accumulation time, from the residual IMV).
struct Swath {
  std::vector<Eigen::Vector3d> left_ecef_m, right_ecef_m;
  std::vector<double> smear_px;
};

struct SceneState {
  double t_s = 0.0;
  Eigen::Vector3d sun_eci = Eigen::Vector3d::UnitX();  ///< unit, Earth -> Sun
  Eigen::Matrix3d R_eci_from_ecef = Eigen::Matrix3d::Identity();
  double earth_a_m = 6378137.0, earth_b_m = 6356752.3;

  Eigen::Vector3d sat_r_eci_m = Eigen::Vector3d(7e6, 0, 0);
  Eigen::Vector3d sat_v_eci_m_s = Eigen::Vector3d(0, 7.5e3, 0);
  Eigen::Quaterniond q_cam_from_eci = Eigen::Quaterniond::Identity();
  bool guided = false;  ///< inside a route (else the nadir attitude between routes)

  bool boresight_hits = false;
  Eigen::Vector3d boresight_ground_ecef_m = Eigen::Vector3d::Zero();

  std::vector<Eigen::Vector3d> orbit_eci_m;  ///< one period centred on t
  GroundPolyline ground_track;               ///< sub-satellite points, same span
  std::vector<GroundPolyline> routes;        ///< every route of the mission
  std::vector<GroundPolyline> footprints;    ///< each array's instantaneous footprint
  Swath swath;
  double smear_scale_px = 0.5;  ///< the colour scale's top (002 §1.2: 0.3-0.5 px required)

  std::vector<std::string> overlay;  ///< text lines: time, route, law, errors

  Eigen::Vector3d boresightEci() const {
    return q_cam_from_eci.conjugate().toRotationMatrix().col(2);
  }
  Eigen::Vector3d toEci(const Eigen::Vector3d& ecef) const { return R_eci_from_ecef * ecef; }
};

/// Green (0) -> yellow -> red (at and above `scale`).
Rgb smearColour(double smear_px, double scale);

}  // namespace vizir::render
