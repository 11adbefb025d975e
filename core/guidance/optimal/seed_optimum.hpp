// Seed 002 §5.2: the analytic optimal scanning program, in the seed's own variables.
//
// Geometry (002 §2.4): the spacecraft at radius r over a local sphere of radius R3 (the central
// ground point's geocentric radius), the boresight at pitch alpha and roll beta relative to the
// orbital frame (program_angles.hpp, eq 3.2), W the spacecraft's velocity relative to the
// ground point in orbital axes. D10 = a22 r, D20 = sqrt(D10^2 + R3^2 - r^2), D0 = D10 - D20 (2.7).
// The reference array is centred at (x, z) with half-length lambda, all relative to f.
//
// Edge labels: the derivation (§5.2, 2.17-2.18) has the left edge at z - lambda; (5.2) prints
// z_L = z + lambda, a swap (OCR trap, doc/models.md §12). The rates below follow the derivation
// and the tests check them against the exact least-squares optimum.
//
// Rates are (w_T, w_K, w_P) in program axes (002 §3.1), relative to the frame in which the
// ground point is fixed; camera axes: (w_x, w_y, w_z) = (w_K, w_T, -w_P).
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>

namespace vizir {

struct SeedScanGeometry {
  double alpha_rad = 0.0, beta_rad = 0.0;
  Eigen::Vector3d W_orb_m_s = Eigen::Vector3d::Zero();
  double r_m = 0.0, R3_m = 0.0;
  double x_f = 0.0, z_f = 0.0, lambda_f = 0.0;  ///< array centre and half-length over f
  double D10() const;
  double D20() const;
  double D0() const { return D10() - D20(); }
};

struct SeedRates {
  double w_t = 0.0, w_k = 0.0, w_p = 0.0;  ///< pitch, roll, yaw rates (program axes), rad/s
  Eigen::Vector3d cam() const { return {w_k, w_t, -w_p}; }
};

/// Eq 5.10 (= 5.7-5.9 with W in orbital axes) at yaw psi; vstar_f = V* / f (1/s).
SeedRates seedOptimalRates(const SeedScanGeometry& g, double psi_rad, double vstar_f);

/// The remaining functional of eq 5.13 (its bracket Q; the functional is Q^2), m/s.
double seedTransverseBracket(const SeedScanGeometry& g, double psi_rad);

/// Left-hand sides of eq 5.16 (Q D20 / r: its zeros are the global minima) and 5.17 (dQ/dpsi
/// D20 / r up to a factor: its zeros the local extrema), as printed.
double seedEq516(const SeedScanGeometry& g, double psi_rad);
double seedEq517(const SeedScanGeometry& g, double psi_rad);

/// Coefficients b1..b12 of eq 5.18 (index 0 unused).
std::array<double, 13> seedB(const SeedScanGeometry& g);

/// Eqs 5.19 and 5.20 in tan(psi) with the b's; `sec_sign` = sign(cos psi) (the seed writes
/// 1/cos psi = sqrt(1 + tan^2 psi), true for cos psi > 0 only).
double seedEq519(const SeedScanGeometry& g, double tan_psi, double sec_sign = 1.0);
double seedEq520(const SeedScanGeometry& g, double tan_psi, double sec_sign = 1.0);

/// How eq 5.30's A is read: as derived, "(b8 - 2 b9 D20/r)", or as printed, "(b8 - 2 b9) D20/r".
enum class SeedAForm { Derived, Printed };

/// Analytic optimal yaws, rad, in (-90, 90] deg: the central-array roots psi_1,2 (5.23) and
/// psi_0 (5.24, of its two roots 90 deg apart the one with the smaller |Q|), and the same with
/// the off-centre corrections of 5.25-5.30. psi_1,2 are absent where 5.23's discriminant is
/// negative. psi_1 takes the + sign of the root.
struct SeedYawRoots {
  std::optional<double> bar1, bar2;
  double bar0 = 0.0;
  std::optional<double> opt1, opt2;
  double opt0 = 0.0;
};
SeedYawRoots seedOptimalYaw(const SeedScanGeometry& g, SeedAForm a_form = SeedAForm::Derived);

/// Fig 5.6: which root the seed uses at (alpha, beta): 0 for psi_opt0 in the two central
/// regions (below/above the lines through (+-5, -+22.5) deg and inside the ellipses of eq 5.31
/// centred at alpha = +-40 deg), 1 for psi_opt1 on the beta < 0 side, 2 for psi_opt2 on beta > 0.
int seedRootZone(double alpha_deg, double beta_deg);

}  // namespace vizir
