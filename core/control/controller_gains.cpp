#include "core/control/controller_gains.hpp"

#include <cmath>

#include "core/dynamics/eigen_spec.hpp"
#include "core/util/errors.hpp"

namespace vizir {

ControllerGains controllerGains(const ControllerSpec& spec, const Eigen::Matrix3d& inertia_ctrl_kg_m2) {
  const bool has_ka = spec.k_a_N_m.has_value();
  const bool has_kw = spec.k_w_N_m_s.has_value();
  if (has_ka != has_kw)
    throw InputError("controller: give both k_a_N_m and k_w_N_m_s, or neither");
  if (has_ka) {
    if (spec.bandwidth_hz || spec.damping)
      throw InputError("controller: give either k_a_N_m/k_w_N_m_s or bandwidth_hz/damping, not both");
    if (!(*spec.k_a_N_m > 0.0) || !(*spec.k_w_N_m_s > 0.0))
      throw InputError("controller: k_a_N_m and k_w_N_m_s must be positive");
    return {*spec.k_a_N_m, *spec.k_w_N_m_s};
  }
  const double bw = spec.bandwidth_hz.value_or(kDefaultControllerBandwidth_hz);
  const double zeta = spec.damping.value_or(kDefaultControllerDamping);
  if (!(bw > 0.0)) throw InputError("controller.bandwidth_hz must be positive");
  if (!(zeta > 0.0)) throw InputError("controller.damping must be positive");
  const double j_max = principalMoments(inertia_ctrl_kg_m2).maxCoeff();
  const double wn = 2.0 * M_PI * bw;
  return {0.5 * j_max * wn * wn, 2.0 * zeta * wn * j_max};
}

}  // namespace vizir
