#include "core/control/sampled_stability.hpp"

#include <cmath>
#include <complex>
#include <sstream>

#include "core/dynamics/eigen_spec.hpp"
#include "core/util/errors.hpp"

namespace vizir {

double sampledLoopSpectralRadius(double J, const ControllerGains& g, double T) {
  const double a11 = 1.0 - T * T / (2.0 * J) * 2.0 * g.k_a_N_m;
  const double a12 = T - T * T / (2.0 * J) * g.k_w_N_m_s;
  const double a21 = -T / J * 2.0 * g.k_a_N_m;
  const double a22 = 1.0 - T / J * g.k_w_N_m_s;
  const double tr = a11 + a22, det = a11 * a22 - a12 * a21;
  const std::complex<double> root = std::sqrt(std::complex<double>(tr * tr / 4.0 - det, 0.0));
  return std::max(std::abs(tr / 2.0 + root), std::abs(tr / 2.0 - root));
}

void checkSampledLoopStable(const Eigen::Matrix3d& J, const ControllerGains& gains, double period_s) {
  const Eigen::Vector3d principal = principalMoments(J);
  for (int i = 0; i < 6; ++i) {
    const double j = i < 3 ? J(i, i) : principal(i - 3);
    const double radius = sampledLoopSpectralRadius(j, gains, period_s);
    if (!(radius < 1.0)) {
      std::ostringstream msg;
      msg << "controller: gains k_a = " << gains.k_a_N_m << " N m, k_w = " << gains.k_w_N_m_s
          << " N m s are unstable with controller.period_s = " << period_s << " s (the sampled loop of "
          << (i < 3 ? "body axis " : "principal axis ") << (i % 3) + 1 << ", J = " << j
          << " kg m^2, has spectral radius " << radius << " >= 1): lower the gains or the period";
      throw InputError(msg.str());
    }
  }
}

}  // namespace vizir
