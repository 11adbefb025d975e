// Vector polynomial representation of guidance (001 eqs 2-9).
//
// The program motion Lambda(t) = q_eci_from_cam (001's Lambda, Lambda' = Lambda o w / 2, w the
// camera's inertial rate in camera axes) is cut into intervals of length T (the last one
// shorter if T does not divide the span). On each, sigma(t) (modified Rodrigues parameters,
// core/math/mrp.hpp) is fitted by sigma_a(t) = sum_{s=0..7} a_s t^s, t from the interval's start,
// through sigma, sigma', sigma'' at both ends (eqs 4, 5) and sigma at T/3 and 2T/3: eq 7 gives
// a0..a2, eqs 8-9 [a3..a7] C = B, solved as B C^-1. The seed's b's read, with the OCR's lost
// brackets restored, b3 = (sigma2 - (a0 + a1 t2 + a2 t2^2)) / t2^3 (likewise b4, b5),
// b6 = (sigma4' - (a1 + 2 a2 t4)) / t4^2, b7 = (sigma4'' - 2 a2) / t4. We solve it with t in
// units of T (the same equations, C independent of T and well conditioned) and scale
// a_s = a~_s / T^s. Consecutive intervals share their end conditions, so the attitude, rate and
// acceleration of the representation are continuous (the smooth gluing of 001).
// Shadow sets: per interval the quaternion sign is that with l0 >= 0 at the interval's middle,
// the other nodes aligned to it, so |sigma| <= 1 there; a switch happens only at a join.
//
// Errors (001): E = conj(Lambda) o Lambda_a, dphi = -2 e0 e (small angles), and
// dw = w - R(E) w_a with R(E) = I + 2 e0 [e x] + 2 [e x]^2 the matrix taking Lambda_a's body axes
// to Lambda's (v_body = E v_a E~). The seed writes C_e = I - 2 [e x] Q_e^T, Q_e = e0 I + [e x],
// which is R(E)^T; the two differ by 2 |e| |w_a|, second order, and only R(E) gives dw = 0 for a
// representation offset by a constant rotation (tests/core/guidance/mrp_fit_test.cpp).
#pragma once

#include <array>
#include <functional>
#include <vector>

#include "core/guidance/attitude_track.hpp"

namespace vizir {

struct MrpInterval {
  double t0_s = 0.0, t1_s = 0.0;
  std::array<Eigen::Vector3d, 8> a;  ///< sigma_a(t) = sum a_s (t - t0)^s, a_s in 1/s^s
  Eigen::Vector3d sigma(double t_s, int derivative = 0) const;
};

struct MrpFitErrors {
  double max_angle_rad = 0.0;      ///< max |dphi|
  double max_rate_rad_s = 0.0;     ///< max |dw|
  double at_angle_s = 0.0, at_rate_s = 0.0;
};

/// The program motion: Lambda = q_eci_from_cam, w and eps in camera axes, at t.
using InertialMotion = std::function<AttitudeSample(double t_s)>;

class MrpRepresentation {
 public:
  MrpRepresentation(const InertialMotion& motion, double t0_s, double t1_s, double interval_s);
  const std::vector<MrpInterval>& intervals() const { return intervals_; }
  /// Lambda_a (q_eci_from_cam), w_a and eps_a at t (clamped to the span).
  AttitudeSample at(double t_s) const;
  /// Errors against the motion, sampled every `step_s` (and at every interval's ends).
  MrpFitErrors errors(const InertialMotion& motion, double step_s) const;

 private:
  std::vector<MrpInterval> intervals_;
};

/// One interval's coefficients (eqs 4-9) from the motion's states at t0, t0 + T/3, t0 + 2T/3,
/// t0 + T with the quaternions already sign-aligned.
MrpInterval fitMrpInterval(double t0_s, double T_s, const std::array<AttitudeSample, 4>& nodes);

/// 001's errors between Lambda (with w) and Lambda_a (with w_a): dphi = -2 e0 e and dw.
void mrpErrors(const AttitudeSample& exact, const AttitudeSample& approx, Eigen::Vector3d* dphi,
               Eigen::Vector3d* dw);

}  // namespace vizir
