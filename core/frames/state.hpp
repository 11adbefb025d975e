// Translational state of a point: position, velocity, acceleration, in one named frame.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products on the vectors

namespace vizir {

/// In ECI (GCRF) axes; v and a are inertial derivatives.
struct StateEci {
  Eigen::Vector3d r_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_m_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d a_m_s2 = Eigen::Vector3d::Zero();
};

/// In ECI (GCRF) axes, position and velocity only: a long series' sample (telemetry, the
/// orbit replay's nodes), 48 bytes instead of 72 when no acceleration is kept.
struct StateRvEci {
  Eigen::Vector3d r_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_m_s = Eigen::Vector3d::Zero();
};

/// In ECEF (ITRF) axes; v and a are derivatives relative to the rotating Earth.
struct StateEcef {
  Eigen::Vector3d r_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_m_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d a_m_s2 = Eigen::Vector3d::Zero();
};

}  // namespace vizir
