// SDP4's deep-space terms (orbital period >= 225 min), VCHK §"Deep space" and the appendix
// routines dscom, dpper, dsinit and dspace, line for line (the sgp4fix corrections the paper
// lists are in: the Lyddane choice on the perturbed inclination, the resonance integration for
// negative times, the negative-inclination handling left to sgp4). C's fmod is kept where the
// paper's code has it: the verification set is matched to its printed digits.
#include <cmath>

#include "core/orbit/sgp4_record.hpp"

namespace vizir::sgp4_detail {

namespace {
// Solar and lunar constants (dscom, dpper).
constexpr double zes = 0.01675, zel = 0.05490;
constexpr double zns = 1.19459e-5, znl = 1.5835218e-4;
constexpr double rptim = 4.37526908801129966e-3;  // Earth rotation, rad/min (7.29211514668855e-5 rad/s)
}  // namespace

Dscom dscom(double epoch, double ep, double argpp, double tc, double inclp, double nodep,
            double np, Record& rec) {
  constexpr double c1ss = 2.9864797e-6, c1l = 4.7968065e-7;
  constexpr double zsinis = 0.39785416, zcosis = 0.91744867;
  constexpr double zcosgs = 0.1945905, zsings = -0.98088458;
  Dscom o{};
  o.nm = np;
  o.em = ep;
  o.snodm = std::sin(nodep);
  o.cnodm = std::cos(nodep);
  o.sinomm = std::sin(argpp);
  o.cosomm = std::cos(argpp);
  o.sinim = std::sin(inclp);
  o.cosim = std::cos(inclp);
  o.emsq = o.em * o.em;
  const double betasq = 1.0 - o.emsq;
  o.rtemsq = std::sqrt(betasq);

  // initialize lunar solar terms
  rec.peo = rec.pinco = rec.plo = rec.pgho = rec.pho = 0.0;
  o.day = epoch + 18261.5 + tc / 1440.0;
  const double xnodce = std::fmod(4.5236020 - 9.2422029e-4 * o.day, kTwoPi);
  const double stem = std::sin(xnodce), ctem = std::cos(xnodce);
  const double zcosil = 0.91375164 - 0.03568096 * ctem;
  const double zsinil = std::sqrt(1.0 - zcosil * zcosil);
  const double zsinhl = 0.089683511 * stem / zsinil;
  const double zcoshl = std::sqrt(1.0 - zsinhl * zsinhl);
  o.gam = 5.8351514 + 0.0019443680 * o.day;
  double zx = 0.39785416 * stem / zsinil;
  const double zy = zcoshl * ctem + 0.91744867 * zsinhl * stem;
  zx = std::atan2(zx, zy);
  zx = o.gam + zx - xnodce;
  const double zcosgl = std::cos(zx), zsingl = std::sin(zx);

  // solar terms first (lsflg 1), then lunar (lsflg 2)
  double zcosg = zcosgs, zsing = zsings, zcosi = zcosis, zsini = zsinis;
  double zcosh = o.cnodm, zsinh = o.snodm, cc = c1ss;
  const double xnoi = 1.0 / o.nm;
  for (int lsflg = 1; lsflg <= 2; ++lsflg) {
    const double a1 = zcosg * zcosh + zsing * zcosi * zsinh;
    const double a3 = -zsing * zcosh + zcosg * zcosi * zsinh;
    const double a7 = -zcosg * zsinh + zsing * zcosi * zcosh;
    const double a8 = zsing * zsini;
    const double a9 = zsing * zsinh + zcosg * zcosi * zcosh;
    const double a10 = zcosg * zsini;
    const double a2 = o.cosim * a7 + o.sinim * a8;
    const double a4 = o.cosim * a9 + o.sinim * a10;
    const double a5 = -o.sinim * a7 + o.cosim * a8;
    const double a6 = -o.sinim * a9 + o.cosim * a10;

    const double x1 = a1 * o.cosomm + a2 * o.sinomm;
    const double x2 = a3 * o.cosomm + a4 * o.sinomm;
    const double x3 = -a1 * o.sinomm + a2 * o.cosomm;
    const double x4 = -a3 * o.sinomm + a4 * o.cosomm;
    const double x5 = a5 * o.sinomm;
    const double x6 = a6 * o.sinomm;
    const double x7 = a5 * o.cosomm;
    const double x8 = a6 * o.cosomm;

    o.z31 = 12.0 * x1 * x1 - 3.0 * x3 * x3;
    o.z32 = 24.0 * x1 * x2 - 6.0 * x3 * x4;
    o.z33 = 12.0 * x2 * x2 - 3.0 * x4 * x4;
    o.z1 = 3.0 * (a1 * a1 + a2 * a2) + o.z31 * o.emsq;
    o.z2 = 6.0 * (a1 * a3 + a2 * a4) + o.z32 * o.emsq;
    o.z3 = 3.0 * (a3 * a3 + a4 * a4) + o.z33 * o.emsq;
    o.z11 = -6.0 * a1 * a5 + o.emsq * (-24.0 * x1 * x7 - 6.0 * x3 * x5);
    o.z12 = -6.0 * (a1 * a6 + a3 * a5) +
            o.emsq * (-24.0 * (x2 * x7 + x1 * x8) - 6.0 * (x3 * x6 + x4 * x5));
    o.z13 = -6.0 * a3 * a6 + o.emsq * (-24.0 * x2 * x8 - 6.0 * x4 * x6);
    o.z21 = 6.0 * a2 * a5 + o.emsq * (24.0 * x1 * x5 - 6.0 * x3 * x7);
    o.z22 = 6.0 * (a4 * a5 + a2 * a6) +
            o.emsq * (24.0 * (x2 * x5 + x1 * x6) - 6.0 * (x4 * x7 + x3 * x8));
    o.z23 = 6.0 * a4 * a6 + o.emsq * (24.0 * x2 * x6 - 6.0 * x4 * x8);
    o.z1 = o.z1 + o.z1 + betasq * o.z31;
    o.z2 = o.z2 + o.z2 + betasq * o.z32;
    o.z3 = o.z3 + o.z3 + betasq * o.z33;
    o.s3 = cc * xnoi;
    o.s2 = -0.5 * o.s3 / o.rtemsq;
    o.s4 = o.s3 * o.rtemsq;
    o.s1 = -15.0 * o.em * o.s4;
    o.s5 = x1 * x3 + x2 * x4;
    o.s6 = x2 * x3 + x1 * x4;
    o.s7 = x2 * x4 - x1 * x3;

    if (lsflg == 1) {  // keep the solar terms, switch to the Moon
      o.ss1 = o.s1; o.ss2 = o.s2; o.ss3 = o.s3; o.ss4 = o.s4;
      o.ss5 = o.s5; o.ss6 = o.s6; o.ss7 = o.s7;
      o.sz1 = o.z1; o.sz2 = o.z2; o.sz3 = o.z3;
      o.sz11 = o.z11; o.sz12 = o.z12; o.sz13 = o.z13;
      o.sz21 = o.z21; o.sz22 = o.z22; o.sz23 = o.z23;
      o.sz31 = o.z31; o.sz32 = o.z32; o.sz33 = o.z33;
      zcosg = zcosgl;
      zsing = zsingl;
      zcosi = zcosil;
      zsini = zsinil;
      zcosh = zcoshl * o.cnodm + zsinhl * o.snodm;
      zsinh = o.snodm * zcoshl - o.cnodm * zsinhl;
      cc = c1l;
    }
  }

  rec.zmol = std::fmod(4.7199672 + 0.22997150 * o.day - o.gam, kTwoPi);
  rec.zmos = std::fmod(6.2565837 + 0.017201977 * o.day, kTwoPi);

  // solar terms
  rec.se2 = 2.0 * o.ss1 * o.ss6;
  rec.se3 = 2.0 * o.ss1 * o.ss7;
  rec.si2 = 2.0 * o.ss2 * o.sz12;
  rec.si3 = 2.0 * o.ss2 * (o.sz13 - o.sz11);
  rec.sl2 = -2.0 * o.ss3 * o.sz2;
  rec.sl3 = -2.0 * o.ss3 * (o.sz3 - o.sz1);
  rec.sl4 = -2.0 * o.ss3 * (-21.0 - 9.0 * o.emsq) * zes;
  rec.sgh2 = 2.0 * o.ss4 * o.sz32;
  rec.sgh3 = 2.0 * o.ss4 * (o.sz33 - o.sz31);
  rec.sgh4 = -18.0 * o.ss4 * zes;
  rec.sh2 = -2.0 * o.ss2 * o.sz22;
  rec.sh3 = -2.0 * o.ss2 * (o.sz23 - o.sz21);

  // lunar terms
  rec.ee2 = 2.0 * o.s1 * o.s6;
  rec.e3 = 2.0 * o.s1 * o.s7;
  rec.xi2 = 2.0 * o.s2 * o.z12;
  rec.xi3 = 2.0 * o.s2 * (o.z13 - o.z11);
  rec.xl2 = -2.0 * o.s3 * o.z2;
  rec.xl3 = -2.0 * o.s3 * (o.z3 - o.z1);
  rec.xl4 = -2.0 * o.s3 * (-21.0 - 9.0 * o.emsq) * zel;
  rec.xgh2 = 2.0 * o.s4 * o.z32;
  rec.xgh3 = 2.0 * o.s4 * (o.z33 - o.z31);
  rec.xgh4 = -18.0 * o.s4 * zel;
  rec.xh2 = -2.0 * o.s2 * o.z22;
  rec.xh3 = -2.0 * o.s2 * (o.z23 - o.z21);
  return o;
}

Periodic dpper(const Record& rec, double t, Periodic p) {
  // solar
  double zm = rec.zmos + zns * t;
  double zf = zm + 2.0 * zes * std::sin(zm);
  double sinzf = std::sin(zf);
  double f2 = 0.5 * sinzf * sinzf - 0.25;
  double f3 = -0.5 * sinzf * std::cos(zf);
  const double ses = rec.se2 * f2 + rec.se3 * f3;
  const double sis = rec.si2 * f2 + rec.si3 * f3;
  const double sls = rec.sl2 * f2 + rec.sl3 * f3 + rec.sl4 * sinzf;
  const double sghs = rec.sgh2 * f2 + rec.sgh3 * f3 + rec.sgh4 * sinzf;
  const double shs = rec.sh2 * f2 + rec.sh3 * f3;
  // lunar
  zm = rec.zmol + znl * t;
  zf = zm + 2.0 * zel * std::sin(zm);
  sinzf = std::sin(zf);
  f2 = 0.5 * sinzf * sinzf - 0.25;
  f3 = -0.5 * sinzf * std::cos(zf);
  const double sel = rec.ee2 * f2 + rec.e3 * f3;
  const double sil = rec.xi2 * f2 + rec.xi3 * f3;
  const double sll = rec.xl2 * f2 + rec.xl3 * f3 + rec.xl4 * sinzf;
  const double sghl = rec.xgh2 * f2 + rec.xgh3 * f3 + rec.xgh4 * sinzf;
  const double shll = rec.xh2 * f2 + rec.xh3 * f3;

  const double pe = ses + sel - rec.peo;
  const double pinc = sis + sil - rec.pinco;
  const double pl = sls + sll - rec.plo;
  double pgh = sghs + sghl - rec.pgho;
  double ph = shs + shll - rec.pho;
  p.inclp = p.inclp + pinc;
  p.ep = p.ep + pe;
  const double sinip = std::sin(p.inclp), cosip = std::cos(p.inclp);

  // Apply the periodics directly (inclination >= 0.2 rad), else by the Lyddane modification
  // (VCHK "Lyddane choice": the test on the perturbed inclination, the GSFC choice).
  if (p.inclp >= 0.2) {
    ph = ph / sinip;
    pgh = pgh - cosip * ph;
    p.argpp = p.argpp + pgh;
    p.nodep = p.nodep + ph;
    p.mp = p.mp + pl;
  } else {
    const double sinop = std::sin(p.nodep), cosop = std::cos(p.nodep);
    double alfdp = sinip * sinop;
    double betdp = sinip * cosop;
    const double dalf = ph * cosop + pinc * cosip * sinop;
    const double dbet = -ph * sinop + pinc * cosip * cosop;
    alfdp = alfdp + dalf;
    betdp = betdp + dbet;
    p.nodep = std::fmod(p.nodep, kTwoPi);  // opsmode 'i': no wrap into [0, 2 pi)
    const double xls = p.mp + p.argpp + pl + pgh + (cosip - pinc * sinip) * p.nodep;
    const double xnoh = p.nodep;
    p.nodep = std::atan2(alfdp, betdp);
    if (std::fabs(xnoh - p.nodep) > kPi) p.nodep += p.nodep < xnoh ? kTwoPi : -kTwoPi;
    p.mp = p.mp + pl;
    p.argpp = xls - p.mp - cosip * p.nodep;
  }
  return p;
}

void dsinit(double cosim, double emsq, double argpo, const Dscom& s, double t, double tc,
            double gsto, double mo, double mdot, double no, double nodeo, double nodedot,
            double xpidot, double ecco, double eccsq, MeanElements& m, Record& rec) {
  constexpr double q22 = 1.7891679e-6, q31 = 2.1460748e-6, q33 = 2.2123015e-7;
  constexpr double root22 = 1.7891679e-6, root44 = 7.3636953e-9, root54 = 2.1765803e-9;
  constexpr double root32 = 3.7393792e-7, root52 = 1.1428639e-7;
  constexpr double x2o3 = 2.0 / 3.0;
  const double sinim = s.sinim;

  // resonance flags: 24 h (one day) or 12 h with e >= 0.5
  rec.irez = 0;
  if (m.nm < 0.0052359877 && m.nm > 0.0034906585) rec.irez = 1;
  if (m.nm >= 8.26e-3 && m.nm <= 9.24e-3 && m.em >= 0.5) rec.irez = 2;

  // solar terms
  const double ses = s.ss1 * zns * s.ss5;
  const double sis = s.ss2 * zns * (s.sz11 + s.sz13);
  const double sls = -zns * s.ss3 * (s.sz1 + s.sz3 - 14.0 - 6.0 * emsq);
  const double sghs = s.ss4 * zns * (s.sz31 + s.sz33 - 6.0);
  double shs = -zns * s.ss2 * (s.sz21 + s.sz23);
  // sgp4fix for 180 deg incl
  if (m.inclm < 5.2359877e-2 || m.inclm > kPi - 5.2359877e-2) shs = 0.0;
  if (sinim != 0.0) shs = shs / sinim;
  const double sgs = sghs - cosim * shs;

  // lunar terms
  rec.dedt = ses + s.s1 * znl * s.s5;
  rec.didt = sis + s.s2 * znl * (s.z11 + s.z13);
  rec.dmdt = sls - znl * s.s3 * (s.z1 + s.z3 - 14.0 - 6.0 * emsq);
  const double sghl = s.s4 * znl * (s.z31 + s.z33 - 6.0);
  double shll = -znl * s.s2 * (s.z21 + s.z23);
  if (m.inclm < 5.2359877e-2 || m.inclm > kPi - 5.2359877e-2) shll = 0.0;
  rec.domdt = sgs + sghl;
  rec.dnodt = shs;
  if (sinim != 0.0) {
    rec.domdt = rec.domdt - cosim / sinim * shll;
    rec.dnodt = rec.dnodt + shll / sinim;
  }

  // deep space resonance effects
  const double dndt = 0.0;
  const double theta = std::fmod(gsto + tc * rptim, kTwoPi);
  m.em = m.em + rec.dedt * t;
  m.inclm = m.inclm + rec.didt * t;
  m.argpm = m.argpm + rec.domdt * t;
  m.nodem = m.nodem + rec.dnodt * t;
  m.mm = m.mm + rec.dmdt * t;

  if (rec.irez == 0) return;
  const double aonv = std::pow(m.nm / xke(), x2o3);

  if (rec.irez == 2) {  // geopotential resonance for 12 hour orbits
    const double cosisq = cosim * cosim;
    const double emo = m.em;
    m.em = ecco;
    const double em = m.em, emsq2 = eccsq;
    const double eoc = em * emsq2;
    const double g201 = -0.306 - (em - 0.64) * 0.440;
    double g211, g310, g322, g410, g422, g520, g521, g532, g533;
    if (em <= 0.65) {
      g211 = 3.616 - 13.2470 * em + 16.2900 * emsq2;
      g310 = -19.302 + 117.3900 * em - 228.4190 * emsq2 + 156.5910 * eoc;
      g322 = -18.9068 + 109.7927 * em - 214.6334 * emsq2 + 146.5816 * eoc;
      g410 = -41.122 + 242.6940 * em - 471.0940 * emsq2 + 313.9530 * eoc;
      g422 = -146.407 + 841.8800 * em - 1629.014 * emsq2 + 1083.4350 * eoc;
      g520 = -532.114 + 3017.977 * em - 5740.032 * emsq2 + 3708.2760 * eoc;
    } else {
      g211 = -72.099 + 331.819 * em - 508.738 * emsq2 + 266.724 * eoc;
      g310 = -346.844 + 1582.851 * em - 2415.925 * emsq2 + 1246.113 * eoc;
      g322 = -342.585 + 1554.908 * em - 2366.899 * emsq2 + 1215.972 * eoc;
      g410 = -1052.797 + 4758.686 * em - 7193.992 * emsq2 + 3651.957 * eoc;
      g422 = -3581.690 + 16178.110 * em - 24462.770 * emsq2 + 12422.520 * eoc;
      if (em > 0.715)
        g520 = -5149.66 + 29936.92 * em - 54087.36 * emsq2 + 31324.56 * eoc;
      else
        g520 = 1464.74 - 4664.75 * em + 3763.64 * emsq2;
    }
    if (em < 0.7) {
      g533 = -919.22770 + 4988.6100 * em - 9064.7700 * emsq2 + 5542.21 * eoc;
      g521 = -822.71072 + 4568.6173 * em - 8491.4146 * emsq2 + 5337.524 * eoc;
      g532 = -853.66600 + 4690.2500 * em - 8624.7700 * emsq2 + 5341.4 * eoc;
    } else {
      g533 = -37995.780 + 161616.52 * em - 229838.20 * emsq2 + 109377.94 * eoc;
      g521 = -51752.104 + 218913.95 * em - 309468.16 * emsq2 + 146349.42 * eoc;
      g532 = -40023.880 + 170470.89 * em - 242699.48 * emsq2 + 115605.82 * eoc;
    }
    const double sini2 = sinim * sinim;
    const double f220 = 0.75 * (1.0 + 2.0 * cosim + cosisq);
    const double f221 = 1.5 * sini2;
    const double f321 = 1.875 * sinim * (1.0 - 2.0 * cosim - 3.0 * cosisq);
    const double f322 = -1.875 * sinim * (1.0 + 2.0 * cosim - 3.0 * cosisq);
    const double f441 = 35.0 * sini2 * f220;
    const double f442 = 39.3750 * sini2 * sini2;
    const double f522 = 9.84375 * sinim *
                        (sini2 * (1.0 - 2.0 * cosim - 5.0 * cosisq) +
                         0.33333333 * (-2.0 + 4.0 * cosim + 6.0 * cosisq));
    const double f523 = sinim * (4.92187512 * sini2 * (-2.0 - 4.0 * cosim + 10.0 * cosisq) +
                                 6.56250012 * (1.0 + 2.0 * cosim - 3.0 * cosisq));
    const double f542 = 29.53125 * sinim *
                        (2.0 - 8.0 * cosim + cosisq * (-12.0 + 8.0 * cosim + 10.0 * cosisq));
    const double f543 = 29.53125 * sinim *
                        (-2.0 - 8.0 * cosim + cosisq * (12.0 + 8.0 * cosim - 10.0 * cosisq));
    const double xno2 = m.nm * m.nm;
    const double ainv2 = aonv * aonv;
    double temp1 = 3.0 * xno2 * ainv2;
    double temp = temp1 * root22;
    rec.d2201 = temp * f220 * g201;
    rec.d2211 = temp * f221 * g211;
    temp1 = temp1 * aonv;
    temp = temp1 * root32;
    rec.d3210 = temp * f321 * g310;
    rec.d3222 = temp * f322 * g322;
    temp1 = temp1 * aonv;
    temp = 2.0 * temp1 * root44;
    rec.d4410 = temp * f441 * g410;
    rec.d4422 = temp * f442 * g422;
    temp1 = temp1 * aonv;
    temp = temp1 * root52;
    rec.d5220 = temp * f522 * g520;
    rec.d5232 = temp * f523 * g532;
    temp = 2.0 * temp1 * root54;
    rec.d5421 = temp * f542 * g521;
    rec.d5433 = temp * f543 * g533;
    rec.xlamo = std::fmod(mo + nodeo + nodeo - theta - theta, kTwoPi);
    rec.xfact = mdot + rec.dmdt + 2.0 * (nodedot + rec.dnodt - rptim) - no;
    m.em = emo;
  }

  if (rec.irez == 1) {  // synchronous resonance terms
    const double g200 = 1.0 + emsq * (-2.5 + 0.8125 * emsq);
    const double g310 = 1.0 + 2.0 * emsq;
    const double g300 = 1.0 + emsq * (-6.0 + 6.60937 * emsq);
    const double f220 = 0.75 * (1.0 + cosim) * (1.0 + cosim);
    const double f311 = 0.9375 * sinim * sinim * (1.0 + 3.0 * cosim) - 0.75 * (1.0 + cosim);
    double f330 = 1.0 + cosim;
    f330 = 1.875 * f330 * f330 * f330;
    rec.del1 = 3.0 * m.nm * m.nm * aonv * aonv;
    rec.del2 = 2.0 * rec.del1 * f220 * g200 * q22;
    rec.del3 = 3.0 * rec.del1 * f330 * g300 * q33 * aonv;
    rec.del1 = rec.del1 * f311 * g310 * q31 * aonv;
    rec.xlamo = std::fmod(mo + nodeo + argpo - theta, kTwoPi);
    rec.xfact = mdot + xpidot - rptim + rec.dmdt + rec.domdt + rec.dnodt - no;
  }
  // initialize the integrator (its state, xli = xlamo, xni = no at atime = 0, is rebuilt by
  // dspace at every call)
  m.nm = no + dndt;
}

void dspace(const Record& rec, double t, MeanElements& m) {
  constexpr double fasx2 = 0.13130908, fasx4 = 2.8843198, fasx6 = 0.37448087;
  constexpr double g22 = 5.7686396, g32 = 0.95240898, g44 = 1.8014998, g52 = 1.0508330,
                   g54 = 4.4108898;
  constexpr double stepp = 720.0, stepn = -720.0, step2 = 259200.0;

  const double tc = t;
  const double theta = std::fmod(rec.gsto + tc * rptim, kTwoPi);
  m.em = m.em + rec.dedt * t;
  m.inclm = m.inclm + rec.didt * t;
  m.argpm = m.argpm + rec.domdt * t;
  m.nodem = m.nodem + rec.dnodt * t;
  m.mm = m.mm + rec.dmdt * t;

  if (rec.irez == 0) return;
  // Update the resonances by Euler-Maclaurin integration in 720-min steps from the epoch
  // ("epoch restart"; sgp4fix: works for negative times).
  double atime = 0.0, xni = rec.no_unkozai, xli = rec.xlamo;
  const double delt = t > 0.0 ? stepp : stepn;
  double xndt = 0.0, xldot = 0.0, xnddt = 0.0, ft = 0.0;
  for (;;) {
    if (rec.irez != 2) {  // near-synchronous
      xndt = rec.del1 * std::sin(xli - fasx2) + rec.del2 * std::sin(2.0 * (xli - fasx4)) +
             rec.del3 * std::sin(3.0 * (xli - fasx6));
      xldot = xni + rec.xfact;
      xnddt = rec.del1 * std::cos(xli - fasx2) + 2.0 * rec.del2 * std::cos(2.0 * (xli - fasx4)) +
              3.0 * rec.del3 * std::cos(3.0 * (xli - fasx6));
      xnddt = xnddt * xldot;
    } else {  // near-half-day
      const double xomi = rec.argpo + rec.argpdot * atime;
      const double x2omi = xomi + xomi;
      const double x2li = xli + xli;
      xndt = rec.d2201 * std::sin(x2omi + xli - g22) + rec.d2211 * std::sin(xli - g22) +
             rec.d3210 * std::sin(xomi + xli - g32) + rec.d3222 * std::sin(-xomi + xli - g32) +
             rec.d4410 * std::sin(x2omi + x2li - g44) + rec.d4422 * std::sin(x2li - g44) +
             rec.d5220 * std::sin(xomi + xli - g52) + rec.d5232 * std::sin(-xomi + xli - g52) +
             rec.d5421 * std::sin(xomi + x2li - g54) + rec.d5433 * std::sin(-xomi + x2li - g54);
      xldot = xni + rec.xfact;
      xnddt = rec.d2201 * std::cos(x2omi + xli - g22) + rec.d2211 * std::cos(xli - g22) +
              rec.d3210 * std::cos(xomi + xli - g32) + rec.d3222 * std::cos(-xomi + xli - g32) +
              rec.d5220 * std::cos(xomi + xli - g52) + rec.d5232 * std::cos(-xomi + xli - g52) +
              2.0 * (rec.d4410 * std::cos(x2omi + x2li - g44) + rec.d4422 * std::cos(x2li - g44) +
                     rec.d5421 * std::cos(xomi + x2li - g54) +
                     rec.d5433 * std::cos(-xomi + x2li - g54));
      xnddt = xnddt * xldot;
    }
    if (std::fabs(t - atime) >= stepp) {
      xli = xli + xldot * delt + xndt * step2;
      xni = xni + xndt * delt + xnddt * step2;
      atime = atime + delt;
    } else {
      ft = t - atime;
      break;
    }
  }
  m.nm = xni + xndt * ft + xnddt * ft * ft * 0.5;
  const double xl = xli + xldot * ft + xndt * ft * ft * 0.5;
  if (rec.irez != 1)
    m.mm = xl - 2.0 * m.nodem + 2.0 * theta;
  else
    m.mm = xl - m.nodem - m.argpm + theta;
  const double dndt = m.nm - rec.no_unkozai;
  m.nm = rec.no_unkozai + dndt;  // as the paper's code (not always m.nm to the last bit)
}

}  // namespace vizir::sgp4_detail
