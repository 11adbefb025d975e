// Classical orbital elements <-> ECI state (Vallado, Fundamentals of Astrodynamics, 4th ed.,
// algorithms 9 "COE2RV" and 10 "RV2COE"). Angles are about the frame's Z axis and XY plane.
#pragma once

#include "core/frames/state.hpp"

namespace vizir {

struct KeplerianElements {
  double a_m = 0.0;  ///< semi-major axis (> 0, elliptic orbits only)
  double e = 0.0;    ///< eccentricity, [0, 1)
  double i_rad = 0.0;
  double raan_rad = 0.0;
  double arg_perigee_rad = 0.0;
  double true_anomaly_rad = 0.0;
};

/// Position and velocity (a = -mu r / r^3, two-body) from elements. Throws InputError for
/// a <= 0 or e outside [0, 1) or a perigee below 0 m radius.
StateEci stateFromElements(const KeplerianElements& el, double mu_m3_s2);

/// Elements of an elliptic state (for tests and reports). For e ~ 0 the split of the argument of
/// latitude between arg_perigee and true_anomaly is arbitrary; use argumentOfLatitude_rad.
KeplerianElements elementsFromState(const StateEci& s, double mu_m3_s2);

/// Argument of latitude u = arg_perigee + true anomaly, from r and v directly, rad in [0, 2 pi).
double argumentOfLatitude_rad(const StateEci& s);

/// Right ascension of the ascending node of the osculating plane about an axis `pole` (unit):
/// measured in the plane normal to `pole` from the projection of ECI X. pole = Z gives the RAAN.
double raanAboutPole_rad(const StateEci& s, const Eigen::Vector3d& pole);

}  // namespace vizir
