#include "core/guidance/optimal/seed_optimum.hpp"

#include <cmath>

#include "core/earth/constants.hpp"
#include "core/guidance/program_angles.hpp"

namespace vizir {
namespace {

struct Program {
  Eigen::Matrix3d a;      // eq 3.2, a(i-1, j-1) = a_ij
  double wxp, wyp, wzp;   // eq 3.12: W . a1, W . a2, W . a3
};

Program program(const SeedScanGeometry& g, double psi) {
  Program p;
  p.a = seedProgramMatrix({g.alpha_rad, g.beta_rad, psi});
  p.wxp = g.W_orb_m_s.dot(p.a.col(0));
  p.wyp = g.W_orb_m_s.dot(p.a.col(1));
  p.wzp = g.W_orb_m_s.dot(p.a.col(2));
  return p;
}

// Wraps an angle to (-90, 90] deg (a root of an equation in tan psi).
double wrapHalfTurn(double psi) {
  while (psi > kPi / 2) psi -= kPi;
  while (psi <= -kPi / 2) psi += kPi;
  return psi;
}

}  // namespace

double SeedScanGeometry::D10() const {
  return std::cos(alpha_rad) * std::cos(beta_rad) * r_m;  // a22 r
}

double SeedScanGeometry::D20() const {
  const double d10 = D10();
  return std::sqrt(std::max(0.0, d10 * d10 + R3_m * R3_m - r_m * r_m));
}

SeedRates seedOptimalRates(const SeedScanGeometry& g, double psi, double vstar_f) {
  const Program p = program(g, psi);
  const double a21 = p.a(1, 0), a23 = p.a(1, 2);
  const double d0 = g.D0(), q = g.r_m / g.D20();
  SeedRates w;
  // Eq 5.10.
  w.w_t = vstar_f - (1.0 + a21 * g.x_f * q) * p.wxp / d0 + g.x_f * p.wyp / d0;
  w.w_k = a23 * g.x_f * q * p.wxp / d0 + (1.0 + (g.x_f * a21 + g.z_f * a23) * q) * p.wzp / d0 -
          g.z_f * p.wyp / d0;
  w.w_p = a23 * q / d0 * (p.wxp - g.x_f * p.wyp);
  return w;
}

double seedTransverseBracket(const SeedScanGeometry& g, double psi) {
  const Program p = program(g, psi);
  const double q = g.r_m / g.D20();
  return p.a(1, 2) * q * p.wzp - (1.0 + (g.x_f * p.a(1, 0) + 2.0 * g.z_f * p.a(1, 2)) * q) * p.wyp -
         g.x_f * p.wxp;  // eq 5.13
}

double seedEq516(const SeedScanGeometry& g, double psi) {
  const Program p = program(g, psi);
  const double rho = g.D20() / g.r_m, a21 = p.a(1, 0), a23 = p.a(1, 2);
  return a23 * p.wzp - p.wyp * rho - g.x_f * (a21 * p.wyp + p.wxp * rho) -
         2.0 * g.z_f * a23 * p.wyp;
}

double seedEq517(const SeedScanGeometry& g, double psi) {
  const Program p = program(g, psi);
  const double rho = g.D20() / g.r_m, a21 = p.a(1, 0), a23 = p.a(1, 2);
  return a21 * p.wzp + a23 * p.wxp + g.x_f * (a23 * p.wyp + p.wzp * rho) -
         2.0 * g.z_f * a21 * p.wyp;
}

std::array<double, 13> seedB(const SeedScanGeometry& g) {
  const double sa = std::sin(g.alpha_rad), ca = std::cos(g.alpha_rad);
  const double sb = std::sin(g.beta_rad), cb = std::cos(g.beta_rad);
  const double s2a = std::sin(2 * g.alpha_rad), c2a = std::cos(2 * g.alpha_rad);
  const double s2b = std::sin(2 * g.beta_rad);
  const double wx = g.W_orb_m_s.x(), wy = g.W_orb_m_s.y(), wz = g.W_orb_m_s.z();
  const double rho = g.D20() / g.r_m;
  std::array<double, 13> b{};
  // Eq 5.18 as printed.
  b[1] = wx * s2a + wy * 2 * sa * sa;
  b[2] = wx * sa * cb - wy * ca * cb - wz * sb;
  b[3] = wx * c2a * sb + wy * s2a * sb - wz * sa * cb;
  b[4] = wx * s2a * sb * sb - 2 * wy * ca * ca * sb * sb + wz * ca * s2b;
  b[5] = wx * sa * cb - wy * ca * cb - wz * sb;
  b[6] = wx * 0.5 * s2a * s2b - wy * ca * ca * s2b - wz * 2 * ca * sb * sb;
  b[7] = wx * sa * sb - wy * ca * sb + wz * cb;
  b[8] = wx * 2 * sa * sa * cb - wy * s2a * cb - wz * 2 * sa * sb;
  b[9] = wx * ca + wy * sa;
  b[10] = wx * s2a * (1 + sb * sb) + wy * 2 * (sa * sa - ca * ca * sb * sb) + wz * ca * s2b;
  b[11] = wx * (-sa * sa * cb + ca * rho) + wy * (0.5 * s2a * cb + sa * rho) + wz * sa * sb;
  b[12] = wx * (0.25 * s2a * s2b + sa * sb * rho) + wy * (-0.5 * ca * ca * s2b - ca * sb * rho) +
          wz * (-ca * sb * sb + cb * rho);
  return b;
}

double seedEq519(const SeedScanGeometry& g, double t, double sec_sign) {
  const auto b = seedB(g);
  const double rho = g.D20() / g.r_m, sec = sec_sign * std::sqrt(1 + t * t);
  return t * t * (b[1] + 2 * b[2] * rho) - 2 * t * b[3] - (b[4] - 2 * b[5] * rho) +
         g.x_f * sec * (t * (b[6] + 2 * b[7] * rho) + (b[8] - 2 * b[9] * rho)) +
         2 * g.z_f * sec * (t * b[8] - b[6]);
}

double seedEq520(const SeedScanGeometry& g, double t, double sec_sign) {
  const auto b = seedB(g);
  const double sec = sec_sign * std::sqrt(1 + t * t);
  return t * t * b[3] + t * b[10] - b[3] + g.x_f * sec * (t * b[11] + b[12]) +
         g.z_f * sec * (t * b[6] + b[8]);
}

SeedYawRoots seedOptimalYaw(const SeedScanGeometry& g, SeedAForm a_form) {
  const auto b = seedB(g);
  const double rho = g.D20() / g.r_m;
  SeedYawRoots out;
  // Central roots: (b10 - c) t^2 - 2 b3 t - c = 0 with c = b4 - 2 b5 D20/r (5.21 with
  // b1 = b10 - b4, b2 = b5), roots (5.23) written as atan2 so that b10 - c -> 0 is harmless.
  const double c = b[4] - 2 * b[5] * rho, den = b[10] - c;
  const double disc = b[3] * b[3] + c * den;
  if (disc >= 0.0) {
    out.bar1 = wrapHalfTurn(std::atan2(b[3] + std::sqrt(disc), den));
    out.bar2 = wrapHalfTurn(std::atan2(b[3] - std::sqrt(disc), den));
  }
  // Eq 5.24: tan 2 psi0 = 2 b3 / b10; of the two roots the extremum with the smaller |Q|.
  const double p0 = 0.5 * std::atan2(2 * b[3], b[10]);
  SeedScanGeometry central = g;
  central.x_f = central.z_f = 0.0;
  const double p0b = wrapHalfTurn(p0 + kPi / 2);
  out.bar0 = std::abs(seedTransverseBracket(central, p0)) <=
                     std::abs(seedTransverseBracket(central, p0b))
                 ? wrapHalfTurn(p0)
                 : p0b;
  // Off-centre corrections, eqs 5.25-5.30.
  auto correct12 = [&](double psi) {
    const double t = std::tan(psi), sec = std::sqrt(1 + t * t);
    const double b89 = a_form == SeedAForm::Derived ? b[8] - 2 * b[9] * rho : (b[8] - 2 * b[9]) * rho;
    const double A = -g.x_f * sec * (t * (b[6] + 2 * b[7] * rho) + b89) -
                     2 * g.z_f * sec * (t * b[8] - b[6]);
    const double B = 2 * t * (1 + t * t) * (b[1] + 2 * b[2] * rho) - 2 * (1 + t * t) * b[3];
    return B != 0.0 ? wrapHalfTurn(psi + A / B) : psi;
  };
  if (out.bar1) out.opt1 = correct12(*out.bar1);
  if (out.bar2) out.opt2 = correct12(*out.bar2);
  {
    const double t = std::tan(out.bar0), sec = std::sqrt(1 + t * t);
    const double C = -g.x_f * sec * (t * b[11] + b[12]) - g.z_f * sec * (t * b[6] + b[8]);
    const double D = 2 * t * (1 + t * t) * b[3] + (1 + t * t) * b[10];
    out.opt0 = D != 0.0 ? wrapHalfTurn(out.bar0 + C / D) : out.bar0;
  }
  return out;
}

int seedRootZone(double alpha_deg, double beta_deg) {
  const double k = 5.0 / 22.5;  // slope of the lines through (+-5, -+22.5) deg
  const double e = beta_deg * beta_deg / (47.0 * 47.0);
  const bool upper = alpha_deg >= k * std::abs(beta_deg) &&
                     (alpha_deg - 40.0) * (alpha_deg - 40.0) / 1600.0 + e <= 1.0;
  const bool lower = alpha_deg <= -k * std::abs(beta_deg) &&
                     (alpha_deg + 40.0) * (alpha_deg + 40.0) / 1600.0 + e <= 1.0;
  if (upper || lower) return 0;
  return beta_deg < 0.0 ? 1 : 2;
}

}  // namespace vizir
