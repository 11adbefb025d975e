// SGP4 initialisation and propagation: VCHK (AIAA 2006-6753) appendix routines sgp4init (with
// initl and gstime) and sgp4, line for line; the deep-space parts are sgp4_deep_space.cpp.
#include "core/orbit/sgp4.hpp"

#include <cmath>

namespace vizir {

using namespace sgp4_detail;

namespace {

constexpr double x2o3 = 2.0 / 3.0;
constexpr double temp4 = 1.5e-12;  // sgp4fix divisor for the divide-by-zero check on inclination

/// VCHK gstime: Greenwich mean sidereal time of a UT1 Julian date by the IAU-82 series, rad.
double gstime(double jdut1) {
  const double tut1 = (jdut1 - 2451545.0) / 36525.0;
  double temp = -6.2e-6 * tut1 * tut1 * tut1 + 0.093104 * tut1 * tut1 +
                (876600.0 * 3600 + 8640184.812866) * tut1 + 67310.54841;  // s
  temp = std::fmod(temp * (kPi / 180.0) / 240.0, kTwoPi);  // 360/86400 = 1/240, to deg, to rad
  if (temp < 0.0) temp += kTwoPi;
  return temp;
}

double xlcofOf(double sinip, double cosip) {
  const double den = std::fabs(cosip + 1.0) > 1.5e-12 ? 1.0 + cosip : temp4;
  return -0.25 * kJ3oJ2 * sinip * (3.0 + 5.0 * cosip) / den;
}

}  // namespace

const char* sgp4ErrorText(Sgp4Error e) {
  switch (e) {
    case Sgp4Error::None: return "no error";
    case Sgp4Error::MeanEccentricity: return "the mean eccentricity left [0, 1) (error 1: drag has decayed the orbit)";
    case Sgp4Error::MeanMotion: return "the mean motion fell to zero or below (error 2)";
    case Sgp4Error::PerturbedEccentricity: return "the perturbed eccentricity left [0, 1] (error 3)";
    case Sgp4Error::SemiLatusRectum: return "the semi-latus rectum became negative (error 4)";
    case Sgp4Error::Decayed: return "the satellite has decayed: its radius is below one Earth radius (error 6)";
  }
  return "unknown error";
}

Sgp4::Sgp4(const Sgp4Elements& el) {
  Record& r = rec_;
  r.epoch = el.epoch_days_1950;
  r.bstar = el.bstar_per_er;
  r.ecco = el.e;
  r.argpo = el.argp_rad;
  r.inclo = el.i_rad;
  r.mo = el.mean_anomaly_rad;
  r.nodeo = el.raan_rad;

  const double ss = 78.0 / kRadiusEarth_km + 1.0;
  const double qzms2ttemp = (120.0 - 78.0) / kRadiusEarth_km;
  const double qzms2t = qzms2ttemp * qzms2ttemp * qzms2ttemp * qzms2ttemp;

  // initl: un-Kozai the mean motion (VCHK "Initialization": Brouwer n from the TLE's Kozai n).
  const double eccsq = r.ecco * r.ecco;
  const double omeosq = 1.0 - eccsq;
  const double rteosq = std::sqrt(omeosq);
  const double cosio = std::cos(r.inclo);
  const double cosio2 = cosio * cosio;
  const double ak = std::pow(xke() / el.n_kozai_rad_min, x2o3);
  const double d1 = 0.75 * kJ2 * (3.0 * cosio2 - 1.0) / (rteosq * omeosq);
  double del = d1 / (ak * ak);
  const double adel = ak * (1.0 - del * del - del * (1.0 / 3.0 + 134.0 * del * del / 81.0));
  del = d1 / (adel * adel);
  r.no_unkozai = el.n_kozai_rad_min / (1.0 + del);
  const double ao = std::pow(xke() / r.no_unkozai, x2o3);
  const double sinio = std::sin(r.inclo);
  const double po = ao * omeosq;
  const double con42 = 1.0 - 5.0 * cosio2;
  r.con41 = -con42 - cosio2 - cosio2;
  const double posq = po * po;
  const double rp = ao * (1.0 - r.ecco);
  r.gsto = gstime(r.epoch + 2433281.5);  // opsmode 'i'

  if (omeosq >= 0.0 || r.no_unkozai >= 0.0) {
    r.isimp = rp < (220.0 / kRadiusEarth_km + 1.0);
    // VCHK "Atmospheric model": s and q0 of the density function, lowered for perigees below
    // 156 km (98 km floor).
    double sfour = ss, qzms24 = qzms2t;
    const double perige = (rp - 1.0) * kRadiusEarth_km;
    if (perige < 156.0) {
      sfour = perige - 78.0;
      if (perige < 98.0) sfour = 20.0;
      const double qzms24temp = (120.0 - sfour) / kRadiusEarth_km;
      qzms24 = qzms24temp * qzms24temp * qzms24temp * qzms24temp;
      sfour = sfour / kRadiusEarth_km + 1.0;
    }
    const double pinvsq = 1.0 / posq;
    const double tsi = 1.0 / (ao - sfour);
    r.eta = ao * r.ecco * tsi;
    const double etasq = r.eta * r.eta;
    const double eeta = r.ecco * r.eta;
    const double psisq = std::fabs(1.0 - etasq);
    const double coef = qzms24 * std::pow(tsi, 4.0);
    const double coef1 = coef / std::pow(psisq, 3.5);
    const double cc2 = coef1 * r.no_unkozai *
                       (ao * (1.0 + 1.5 * etasq + eeta * (4.0 + etasq)) +
                        0.375 * kJ2 * tsi / psisq * r.con41 * (8.0 + 3.0 * etasq * (8.0 + etasq)));
    r.cc1 = r.bstar * cc2;
    double cc3 = 0.0;
    if (r.ecco > 1.0e-4) cc3 = -2.0 * coef * tsi * kJ3oJ2 * r.no_unkozai * sinio / r.ecco;
    r.x1mth2 = 1.0 - cosio2;
    r.cc4 = 2.0 * r.no_unkozai * coef1 * ao * omeosq *
            (r.eta * (2.0 + 0.5 * etasq) + r.ecco * (0.5 + 2.0 * etasq) -
             kJ2 * tsi / (ao * psisq) *
                 (-3.0 * r.con41 * (1.0 - 2.0 * eeta + etasq * (1.5 - 0.5 * eeta)) +
                  0.75 * r.x1mth2 * (2.0 * etasq - eeta * (1.0 + etasq)) * std::cos(2.0 * r.argpo)));
    r.cc5 = 2.0 * coef1 * ao * omeosq * (1.0 + 2.75 * (etasq + eeta) + eeta * etasq);
    // secular rates of the mean anomaly, perigee and node (J2, J2^2, J4)
    const double cosio4 = cosio2 * cosio2;
    const double temp1 = 1.5 * kJ2 * pinvsq * r.no_unkozai;
    const double temp2 = 0.5 * temp1 * kJ2 * pinvsq;
    const double temp3 = -0.46875 * kJ4 * pinvsq * pinvsq * r.no_unkozai;
    r.mdot = r.no_unkozai + 0.5 * temp1 * rteosq * r.con41 +
             0.0625 * temp2 * rteosq * (13.0 - 78.0 * cosio2 + 137.0 * cosio4);
    r.argpdot = -0.5 * temp1 * con42 + 0.0625 * temp2 * (7.0 - 114.0 * cosio2 + 395.0 * cosio4) +
                temp3 * (3.0 - 36.0 * cosio2 + 49.0 * cosio4);
    const double xhdot1 = -temp1 * cosio;
    r.nodedot = xhdot1 + (0.5 * temp2 * (4.0 - 19.0 * cosio2) + 2.0 * temp3 * (3.0 - 7.0 * cosio2)) * cosio;
    const double xpidot = r.argpdot + r.nodedot;
    r.omgcof = r.bstar * cc3 * std::cos(r.argpo);
    r.xmcof = 0.0;
    if (r.ecco > 1.0e-4) r.xmcof = -x2o3 * coef * r.bstar / eeta;
    r.nodecf = 3.5 * omeosq * xhdot1 * r.cc1;
    r.t2cof = 1.5 * r.cc1;
    r.xlcof = xlcofOf(sinio, cosio);
    r.aycof = -0.5 * kJ3oJ2 * sinio;
    const double delmotemp = 1.0 + r.eta * std::cos(r.mo);
    r.delmo = delmotemp * delmotemp * delmotemp;
    r.sinmao = std::sin(r.mo);
    r.x7thm1 = 7.0 * cosio2 - 1.0;

    // VCHK "Deep space": periods of 225 min or more.
    if (2.0 * kPi / r.no_unkozai >= 225.0) {
      r.deep_space = true;
      r.isimp = true;
      const double tc = 0.0;
      const Dscom s = dscom(r.epoch, r.ecco, r.argpo, tc, r.inclo, r.nodeo, r.no_unkozai, r);
      // dpper at initialisation (init = 'y') leaves the elements as they are.
      MeanElements m;
      m.em = s.em;
      m.argpm = 0.0;
      m.inclm = r.inclo;
      m.mm = 0.0;
      m.nm = s.nm;
      m.nodem = 0.0;
      dsinit(s.cosim, s.emsq, r.argpo, s, 0.0, tc, r.gsto, r.mo, r.mdot, r.no_unkozai, r.nodeo,
             r.nodedot, xpidot, r.ecco, eccsq, m, r);
    }

    // higher-order drag coefficients (not for the simplified model)
    if (!r.isimp) {
      const double cc1sq = r.cc1 * r.cc1;
      r.d2 = 4.0 * ao * tsi * cc1sq;
      const double temp = r.d2 * tsi * r.cc1 / 3.0;
      r.d3 = (17.0 * ao + sfour) * temp;
      r.d4 = 0.5 * temp * ao * tsi * (221.0 * ao + 31.0 * sfour) * r.cc1;
      r.t3cof = r.d2 + 2.0 * cc1sq;
      r.t4cof = 0.25 * (3.0 * r.d3 + r.cc1 * (12.0 * r.d2 + 10.0 * cc1sq));
      r.t5cof = 0.2 * (3.0 * r.d4 + 12.0 * r.cc1 * r.d3 + 6.0 * r.d2 * r.d2 +
                       15.0 * cc1sq * (2.0 * r.d2 + cc1sq));
    }
  }
  init_error_ = propagate(0.0).error;
}

Sgp4State Sgp4::propagate(double tsince_min) const {
  const Record& r = rec_;
  Sgp4State out;
  const double vkmpersec = kRadiusEarth_km * xke() / 60.0;
  const double t = tsince_min;

  // secular gravity and atmospheric drag (VCHK "sgp4": update for secular gravity and drag)
  const double xmdf = r.mo + r.mdot * t;
  const double argpdf = r.argpo + r.argpdot * t;
  const double nodedf = r.nodeo + r.nodedot * t;
  double argpm = argpdf;
  double mm = xmdf;
  const double t2 = t * t;
  double nodem = nodedf + r.nodecf * t2;
  double tempa = 1.0 - r.cc1 * t;
  double tempe = r.bstar * r.cc4 * t;
  double templ = r.t2cof * t2;
  if (!r.isimp) {
    const double delomg = r.omgcof * t;
    const double delmtemp = 1.0 + r.eta * std::cos(xmdf);
    const double delm = r.xmcof * (delmtemp * delmtemp * delmtemp - r.delmo);
    const double temp = delomg + delm;
    mm = xmdf + temp;
    argpm = argpdf - temp;
    const double t3 = t2 * t, t4 = t3 * t;
    tempa = tempa - r.d2 * t2 - r.d3 * t3 - r.d4 * t4;
    tempe = tempe + r.bstar * r.cc5 * (std::sin(mm) - r.sinmao);
    templ = templ + r.t3cof * t3 + t4 * (r.t4cof + t * r.t5cof);
  }

  double nm = r.no_unkozai, em = r.ecco, inclm = r.inclo;
  if (r.deep_space) {
    MeanElements m{em, argpm, inclm, mm, nm, nodem};
    dspace(r, t, m);
    em = m.em;
    argpm = m.argpm;
    inclm = m.inclm;
    mm = m.mm;
    nm = m.nm;
    nodem = m.nodem;
  }
  if (nm <= 0.0) {
    out.error = Sgp4Error::MeanMotion;
    return out;
  }
  const double am = std::pow(xke() / nm, x2o3) * tempa * tempa;
  nm = xke() / std::pow(am, 1.5);
  em = em - tempe;
  if (em >= 1.0 || em < -0.001) {
    out.error = Sgp4Error::MeanEccentricity;
    return out;
  }
  if (em < 1.0e-6) em = 1.0e-6;
  mm = mm + r.no_unkozai * templ;
  double xlm = mm + argpm + nodem;
  nodem = std::fmod(nodem, kTwoPi);
  argpm = std::fmod(argpm, kTwoPi);
  xlm = std::fmod(xlm, kTwoPi);
  mm = std::fmod(xlm - argpm - nodem, kTwoPi);

  // lunar-solar periodics (deep space)
  const double sinim = std::sin(inclm), cosim = std::cos(inclm);
  Periodic p{em, inclm, nodem, argpm, mm};
  double sinip = sinim, cosip = cosim;
  double aycof = r.aycof, xlcof = r.xlcof, con41 = r.con41, x1mth2 = r.x1mth2, x7thm1 = r.x7thm1;
  if (r.deep_space) {
    p = dpper(r, t, p);
    if (p.inclp < 0.0) {
      p.inclp = -p.inclp;
      p.nodep = p.nodep + kPi;
      p.argpp = p.argpp - kPi;
    }
    if (p.ep < 0.0 || p.ep > 1.0) {
      out.error = Sgp4Error::PerturbedEccentricity;
      return out;
    }
    sinip = std::sin(p.inclp);
    cosip = std::cos(p.inclp);
    aycof = -0.5 * kJ3oJ2 * sinip;
    xlcof = xlcofOf(sinip, cosip);
  }

  // long-period periodics
  const double axnl = p.ep * std::cos(p.argpp);
  double temp = 1.0 / (am * (1.0 - p.ep * p.ep));
  const double aynl = p.ep * std::sin(p.argpp) + temp * aycof;
  const double xl = p.mp + p.argpp + p.nodep + temp * xlcof * axnl;

  // Kepler's equation (VCHK "sgp4": solve Kepler's equation, steps limited to 0.95 rad)
  const double u = std::fmod(xl - p.nodep, kTwoPi);
  double eo1 = u, tem5 = 9999.9, sineo1 = 0.0, coseo1 = 0.0;
  for (int ktr = 1; std::fabs(tem5) >= 1.0e-12 && ktr <= 10; ++ktr) {
    sineo1 = std::sin(eo1);
    coseo1 = std::cos(eo1);
    tem5 = 1.0 - coseo1 * axnl - sineo1 * aynl;
    tem5 = (u - aynl * coseo1 + axnl * sineo1 - eo1) / tem5;
    if (std::fabs(tem5) >= 0.95) tem5 = tem5 > 0.0 ? 0.95 : -0.95;
    eo1 = eo1 + tem5;
  }

  // short-period preliminary quantities
  const double ecose = axnl * coseo1 + aynl * sineo1;
  const double esine = axnl * sineo1 - aynl * coseo1;
  const double el2 = axnl * axnl + aynl * aynl;
  const double pl = am * (1.0 - el2);
  if (pl < 0.0) {
    out.error = Sgp4Error::SemiLatusRectum;
    return out;
  }
  const double rl = am * (1.0 - ecose);
  const double rdotl = std::sqrt(am) * esine / rl;
  const double rvdotl = std::sqrt(pl) / rl;
  const double betal = std::sqrt(1.0 - el2);
  temp = esine / (1.0 + betal);
  const double sinu = am / rl * (sineo1 - aynl - axnl * temp);
  const double cosu = am / rl * (coseo1 - axnl + aynl * temp);
  double su = std::atan2(sinu, cosu);
  const double sin2u = (cosu + cosu) * sinu;
  const double cos2u = 1.0 - 2.0 * sinu * sinu;
  temp = 1.0 / pl;
  const double temp1 = 0.5 * kJ2 * temp;
  const double temp2 = temp1 * temp;
  if (r.deep_space) {
    const double cosisq = cosip * cosip;
    con41 = 3.0 * cosisq - 1.0;
    x1mth2 = 1.0 - cosisq;
    x7thm1 = 7.0 * cosisq - 1.0;
  }

  // short-period periodics
  const double mrt = rl * (1.0 - 1.5 * temp2 * betal * con41) + 0.5 * temp1 * x1mth2 * cos2u;
  su = su - 0.25 * temp2 * x7thm1 * sin2u;
  const double xnode = p.nodep + 1.5 * temp2 * cosip * sin2u;
  const double xinc = p.inclp + 1.5 * temp2 * cosip * sinip * cos2u;
  const double mvt = rdotl - nm * temp1 * x1mth2 * sin2u / xke();
  const double rvdot = rvdotl + nm * temp1 * (x1mth2 * cos2u + 1.5 * con41) / xke();

  // orientation vectors
  const double sinsu = std::sin(su), cossu = std::cos(su);
  const double snod = std::sin(xnode), cnod = std::cos(xnode);
  const double sini = std::sin(xinc), cosi = std::cos(xinc);
  const double xmx = -snod * cosi, xmy = cnod * cosi;
  const Eigen::Vector3d uv(xmx * sinsu + cnod * cossu, xmy * sinsu + snod * cossu, sini * sinsu);
  const Eigen::Vector3d vv(xmx * cossu - cnod * sinsu, xmy * cossu - snod * sinsu, sini * cossu);

  // position and velocity (km, km/s)
  const double mr = mrt * kRadiusEarth_km;
  out.r_teme_km = Eigen::Vector3d(mr * uv.x(), mr * uv.y(), mr * uv.z());
  out.v_teme_km_s = Eigen::Vector3d((mvt * uv.x() + rvdot * vv.x()) * vkmpersec,
                                    (mvt * uv.y() + rvdot * vv.y()) * vkmpersec,
                                    (mvt * uv.z() + rvdot * vv.z()) * vkmpersec);
  if (mrt < 1.0) out.error = Sgp4Error::Decayed;  // sgp4fix: decay below the Earth's radius
  return out;
}

}  // namespace vizir
