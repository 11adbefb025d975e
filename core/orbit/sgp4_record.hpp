// Internals of core/orbit/sgp4.hpp: the coefficients sgp4init computes (VCHK's "elsetrec"), the
// WGS-72 constants, and the deep-space routines of VCHK's appendix (sgp4_deep_space.cpp).
// Names are the paper's, so that each line can be read against it.
#pragma once

#include <cmath>

namespace vizir::sgp4_detail {

// VCHK "Gravitational constants", WGS-72 (getgravconst "wgs72").
constexpr double kMu_km3_s2 = 398600.8;
constexpr double kRadiusEarth_km = 6378.135;
constexpr double kJ2 = 0.001082616;
constexpr double kJ3 = -0.00000253881;
constexpr double kJ4 = -0.00000165597;
constexpr double kJ3oJ2 = kJ3 / kJ2;
inline double xke() { return 60.0 / std::sqrt(kRadiusEarth_km * kRadiusEarth_km * kRadiusEarth_km / kMu_km3_s2); }

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;

struct Record {
  // elements (sgp4init's inputs; for deep space as dpper leaves them at the epoch)
  double epoch = 0.0;  ///< days since 1950 Jan 0
  double bstar = 0.0, ecco = 0.0, argpo = 0.0, inclo = 0.0, mo = 0.0, nodeo = 0.0;
  double no_unkozai = 0.0;  ///< Brouwer mean motion, rad/min
  // near-Earth coefficients
  bool isimp = false;  ///< perigee below 220 km: the simplified drag terms
  double aycof = 0.0, con41 = 0.0, cc1 = 0.0, cc4 = 0.0, cc5 = 0.0, d2 = 0.0, d3 = 0.0, d4 = 0.0;
  double delmo = 0.0, eta = 0.0, argpdot = 0.0, omgcof = 0.0, sinmao = 0.0;
  double t2cof = 0.0, t3cof = 0.0, t4cof = 0.0, t5cof = 0.0;
  double x1mth2 = 0.0, x7thm1 = 0.0, mdot = 0.0, nodedot = 0.0, xlcof = 0.0, xmcof = 0.0,
         nodecf = 0.0;
  // deep space
  bool deep_space = false;  ///< VCHK method 'd'
  int irez = 0;             ///< 0 none, 1 one-day (24 h) resonance, 2 half-day (12 h)
  double d2201 = 0.0, d2211 = 0.0, d3210 = 0.0, d3222 = 0.0, d4410 = 0.0, d4422 = 0.0,
         d5220 = 0.0, d5232 = 0.0, d5421 = 0.0, d5433 = 0.0;
  double dedt = 0.0, del1 = 0.0, del2 = 0.0, del3 = 0.0, didt = 0.0, dmdt = 0.0, dnodt = 0.0,
         domdt = 0.0;
  double e3 = 0.0, ee2 = 0.0, peo = 0.0, pgho = 0.0, pho = 0.0, pinco = 0.0, plo = 0.0;
  double se2 = 0.0, se3 = 0.0, sgh2 = 0.0, sgh3 = 0.0, sgh4 = 0.0, sh2 = 0.0, sh3 = 0.0,
         si2 = 0.0, si3 = 0.0, sl2 = 0.0, sl3 = 0.0, sl4 = 0.0;
  double gsto = 0.0, xfact = 0.0;
  double xgh2 = 0.0, xgh3 = 0.0, xgh4 = 0.0, xh2 = 0.0, xh3 = 0.0, xi2 = 0.0, xi3 = 0.0,
         xl2 = 0.0, xl3 = 0.0, xl4 = 0.0;
  double xlamo = 0.0, zmol = 0.0, zmos = 0.0;
};

/// Mean elements being propagated (the "m" variables of VCHK's sgp4 and dspace).
struct MeanElements {
  double em = 0.0, argpm = 0.0, inclm = 0.0, mm = 0.0, nm = 0.0, nodem = 0.0;
};

/// The intermediate values dscom hands to dsinit.
struct Dscom {
  double snodm, cnodm, sinim, cosim, sinomm, cosomm, day, em, emsq, gam, rtemsq;
  double s1, s2, s3, s4, s5, s6, s7;
  double ss1, ss2, ss3, ss4, ss5, ss6, ss7;
  double sz1, sz2, sz3, sz11, sz12, sz13, sz21, sz22, sz23, sz31, sz32, sz33;
  double z1, z2, z3, z11, z12, z13, z21, z22, z23, z31, z32, z33;
  double nm;
};

/// dscom: lunar and solar terms at the epoch (fills rec's e3 ... zmos, peo ... = 0).
Dscom dscom(double epoch, double ep, double argpp, double tc, double inclp, double nodep,
            double np, Record& rec);

/// Perturbed elements with the lunisolar periodics (dpper, init = 'n'), at t minutes.
struct Periodic {
  double ep, inclp, nodep, argpp, mp;
};
Periodic dpper(const Record& rec, double t, Periodic p);

/// dsinit: the deep-space secular rates and resonance coefficients (into rec). `mean` holds
/// em, argpm, inclm, mm, nm, nodem as sgp4init passes them.
void dsinit(double cosim, double emsq, double argpo, const Dscom& s, double t, double tc,
            double gsto, double mo, double mdot, double no, double nodeo, double nodedot,
            double xpidot, double ecco, double eccsq, MeanElements& mean, Record& rec);

/// dspace: secular lunisolar rates and the resonance integration to t (restarted at the epoch).
void dspace(const Record& rec, double t, MeanElements& mean);

}  // namespace vizir::sgp4_detail
