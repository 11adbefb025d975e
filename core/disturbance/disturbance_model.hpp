// The external torques acting on the true spacecraft, each switchable (DisturbancesSpec):
// gravity gradient and aerodynamic (seed 000 §3.2), magnetic (residual dipole, ours). The
// inertia error of 000 §3.2 (M_in) is not an external torque: it appears by itself because the
// plant integrates the true J while the controller uses J - inertia_error (see ClosedLoop).
//
// Split in two for speed: prepare() does the attitude-independent part once per time
// (density, relative velocity, field in ECI); evaluate() projects into body axes.
#pragma once

#include <Eigen/Core>

#include "core/disturbance/aerodynamic.hpp"
#include "core/disturbance/orbit_environment.hpp"
#include "core/mission/mission.hpp"

namespace vizir {

struct DisturbanceSwitches {
  bool gravity_gradient = true;
  bool aerodynamic = true;
  bool magnetic = false;
};

struct DisturbanceTorques {
  Eigen::Vector3d gravity_gradient_N_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d aerodynamic_N_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d magnetic_N_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d total_N_m() const { return gravity_gradient_N_m + aerodynamic_N_m + magnetic_N_m; }
};

/// Attitude-independent quantities at one time, ECI axes.
struct DisturbanceEnvironment {
  Eigen::Vector3d r_eci_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_rel_eci_m_s = Eigen::Vector3d::Zero();  ///< v - Omega_E x r
  double density_kg_m3 = 0.0;
  Eigen::Vector3d field_eci_T = Eigen::Vector3d::Zero();
};

class DisturbanceModel {
 public:
  /// density_scale multiplies the exponential atmosphere's density (> 0).
  DisturbanceModel(const Eigen::Matrix3d& inertia_truth_kg_m2, const DisturbanceSwitches& on,
                   const AerodynamicConfig& aero, const Eigen::Vector3d& residual_dipole_body_A_m2,
                   double density_scale = 1.0);

  /// From the scenario: truth inertia = spacecraft.inertia_kg_m2; drag from spacecraft.drag
  /// or defaultAerodynamicConfig() when absent.
  static DisturbanceModel fromSpec(const SpacecraftSpec& spacecraft,
                                    const DisturbancesSpec& disturbances, double density_scale = 1.0);

  DisturbanceEnvironment prepare(const OrbitEnvironment& env) const;
  DisturbanceTorques evaluate(const Eigen::Matrix3d& R_body_from_eci,
                              const DisturbanceEnvironment& denv) const;

  const DisturbanceSwitches& switches() const { return on_; }
  const AerodynamicConfig& aerodynamic() const { return aero_; }

 private:
  Eigen::Matrix3d inertia_kg_m2_;
  DisturbanceSwitches on_;
  AerodynamicConfig aero_;
  Eigen::Vector3d dipole_body_A_m2_;
  double density_scale_;
};

}  // namespace vizir
