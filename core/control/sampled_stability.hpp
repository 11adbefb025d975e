// Stability of the PD loop of 000 eq 7 as it is really run: sampled every period T with a
// zero-order hold. Per axis (the linearised loop of 000 §3.2, S = 2 alpha), the plant
// J alpha'' = u with u_k = -(2 k_a alpha_k + k_w alpha'_k) held over [t_k, t_k + T] gives
//   x_{k+1} = (Phi - Gamma K) x_k,  Phi = [[1, T], [0, 1]],  Gamma = [T^2/(2J), T/J],
//   K = [2 k_a, k_w],
// stable iff both eigenvalues lie inside the unit circle (Jury: |det| < 1, |tr| < 1 + det).
// Continuous-time the law is stable for any positive gains; sampled, gains that are too high
// for the period (w_n T of order 1 or more) make it diverge: a spectral radius of 1 or more.
#pragma once

#include <Eigen/Core>

#include "core/control/controller_gains.hpp"

namespace vizir {

/// Spectral radius of the sampled loop of one axis with moment of inertia J.
double sampledLoopSpectralRadius(double inertia_kg_m2, const ControllerGains& gains, double period_s);

/// Throws InputError (naming the gains, the period, the axis and the radius) when any axis of
/// the true inertia's diagonal or principal moments gives a radius of 1 or more.
void checkSampledLoopStable(const Eigen::Matrix3d& inertia_kg_m2, const ControllerGains& gains, double period_s);

}  // namespace vizir
