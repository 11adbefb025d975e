#include "core/disturbance/disturbance_model.hpp"

#include <cmath>

#include "core/earth/constants.hpp"
#include "core/disturbance/exponential_atmosphere.hpp"
#include "core/disturbance/gravity_gradient.hpp"
#include "core/disturbance/magnetic_dipole.hpp"
#include "core/dynamics/eigen_spec.hpp"
#include "core/util/errors.hpp"

namespace vizir {

DisturbanceModel::DisturbanceModel(const Eigen::Matrix3d& inertia_truth_kg_m2,
                                   const DisturbanceSwitches& on, const AerodynamicConfig& aero,
                                   const Eigen::Vector3d& residual_dipole_body_A_m2,
                                   double density_scale)
    : inertia_kg_m2_(inertia_truth_kg_m2),
      on_(on),
      aero_(aero),
      dipole_body_A_m2_(residual_dipole_body_A_m2),
      density_scale_(density_scale) {
  if (!(aero.area_m2 >= 0.0) || !(aero.cd >= 0.0))
    throw InputError("spacecraft.drag: area_m2 and cd must be non-negative");
  if (!(density_scale > 0.0) || !std::isfinite(density_scale))
    throw InputError("atmosphere density scale must be positive");
}

DisturbanceModel DisturbanceModel::fromSpec(const SpacecraftSpec& spacecraft,
                                             const DisturbancesSpec& disturbances,
                                             double density_scale) {
  AerodynamicConfig aero = defaultAerodynamicConfig();
  if (spacecraft.drag) {
    aero.area_m2 = spacecraft.drag->area_m2;
    aero.cd = spacecraft.drag->cd;
    aero.cp_offset_body_m = toEigen(spacecraft.drag->cp_offset_m);
  }
  DisturbanceSwitches on{disturbances.gravity_gradient, disturbances.aerodynamic,
                         disturbances.magnetic};
  return DisturbanceModel(toEigen(spacecraft.inertia_kg_m2), on, aero,
                          toEigen(spacecraft.residual_dipole_A_m2), density_scale);
}

DisturbanceEnvironment DisturbanceModel::prepare(const OrbitEnvironment& env) const {
  DisturbanceEnvironment d;
  d.r_eci_m = env.r_eci_m;
  if (on_.aerodynamic) {
    // Omega_E along ECEF Z, expressed in ECI: R_ecef_from_eci^T z.
    const Eigen::Vector3d omega_e_eci =
        kEarthRate_rad_s * env.R_ecef_from_eci.row(2).transpose();
    d.v_rel_eci_m_s = env.v_eci_m_s - omega_e_eci.cross(env.r_eci_m);
    const Eigen::Vector3d r_ecef = env.R_ecef_from_eci * env.r_eci_m;
    d.density_kg_m3 = density_scale_ *
        exponentialAtmosphereDensity_kg_m3(approximateAltitude_m(r_ecef.norm(), r_ecef.z()));
  }
  if (on_.magnetic) {
    const Eigen::Vector3d r_ecef = env.R_ecef_from_eci * env.r_eci_m;
    d.field_eci_T = env.R_ecef_from_eci.transpose() * dipole_field_ecef_T(r_ecef);
  }
  return d;
}

DisturbanceTorques DisturbanceModel::evaluate(const Eigen::Matrix3d& R_body_from_eci,
                                              const DisturbanceEnvironment& denv) const {
  DisturbanceTorques t;
  if (on_.gravity_gradient)
    t.gravity_gradient_N_m = gravity_gradient_torque_N_m(inertia_kg_m2_, R_body_from_eci * denv.r_eci_m);
  if (on_.aerodynamic)
    t.aerodynamic_N_m =
        aerodynamic_torque_N_m(aero_, denv.density_kg_m3, R_body_from_eci * denv.v_rel_eci_m_s);
  if (on_.magnetic)
    t.magnetic_N_m = magnetic_torque_N_m(dipole_body_A_m2_, R_body_from_eci * denv.field_eci_T);
  return t;
}

}  // namespace vizir
