// Everything a guidance law needs to know about the world at time t: the spacecraft's state in
// ECI and ECEF, the Earth's orientation, the orbital frame of 002 §2.1 and its rotation, the
// ellipsoid and the camera. Built once per mission computation from the scenario.
#pragma once

#include <memory>
#include <optional>

#include "core/earth/ellipsoid.hpp"
#include "core/frames/earth_rotation.hpp"
#include "core/frames/state.hpp"
#include "core/imaging/camera.hpp"
#include "core/mission/mission.hpp"
#include "core/orbit/ephemeris.hpp"
#include "core/time/time_scales.hpp"

namespace vizir {

struct SpacecraftSample {
  double t_s = 0.0;
  StateEci eci;
  StateEcef ecef;
  Eigen::Matrix3d R_ecef_from_eci;
  Eigen::Matrix3d R_orbital_from_eci;  ///< rows X_o, Y_o, Z_o (002 §2.1) in ECI
  /// Angular velocity of the orbital frame relative to ECI, ECI axes:
  /// w = -(v . X_o / r) Z_o - ((r x a) . X_o / |h|) Y_o (the second term is the plane's turn
  /// under J2; zero for a Keplerian orbit).
  Eigen::Vector3d w_orbital_eci_rad_s;
};

class GuidanceEnvironment {
 public:
  /// Prepares the ephemeris and Earth rotation for [t0_s, t1_s] (seconds from the epoch).
  /// `earth` overrides the mission's ellipsoid (tests against references on other ellipsoids).
  GuidanceEnvironment(const Mission& mission, double t0_s, double t1_s,
                      std::optional<Ellipsoid> earth = std::nullopt);

  SpacecraftSample at(double t_s) const;
  const Ellipsoid& ellipsoid() const { return ellipsoid_; }
  const Camera& camera() const { return camera_; }
  const EarthRotation& earthRotation() const { return earth_; }
  const MissionClock& clock() const { return clock_; }
  const Ephemeris& ephemeris() const { return *ephemeris_; }

 private:
  MissionClock clock_;
  EarthRotation earth_;
  Ellipsoid ellipsoid_;
  Camera camera_;
  std::unique_ptr<Ephemeris> ephemeris_;
};

}  // namespace vizir
