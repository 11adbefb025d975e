#include "core/time/time_scales.hpp"

#include <cmath>
#include <erfa.h>
#include <string>

#include "core/time/time_constants.hpp"
#include "core/util/errors.hpp"

namespace vizir {
namespace {

JulianDate2 j2000Split(double d1, double d2) { return JulianDate2{kJ2000Jd, (d1 - kJ2000Jd) + d2}; }

double datAtUtc(double utc1, double utc2) {
  int iy, im, id;
  double fd;
  if (eraJd2cal(utc1, utc2, &iy, &im, &id, &fd) != 0) throw InputError("date outside ERFA's range");
  double dat = 0.0;
  if (eraDat(iy, im, id, fd, &dat) < 0) throw InputError("eraDat rejected the date");
  return dat;
}

}  // namespace

MissionClock::MissionClock(const JulianDate2& epoch_utc) : epoch_utc_(epoch_utc) {
  double a1, a2;
  if (eraUtctai(epoch_utc.jd1, epoch_utc.jd2, &a1, &a2) < 0)
    throw InputError("epoch rejected by ERFA (eraUtctai)");
  tai_epoch_jd2_ = (a1 - kJ2000Jd) + a2;
  dat_epoch_s_ = datAtUtc(epoch_utc.jd1, epoch_utc.jd2);
  epoch_utc_day_ = std::floor(epoch_utc.jd2);
  epoch_utc_frac_ = epoch_utc.jd2 - epoch_utc_day_;

  // Find the first month start after the epoch where TAI-UTC changes (leap seconds are inserted
  // at the end of a month), scanning ~30 years. The fast span ends at 0h UTC of the day before
  // (the leap-second day, whose quasi-JD is stretched).
  int iy, im, id;
  double fd;
  eraJd2cal(epoch_utc.jd1, epoch_utc.jd2, &iy, &im, &id, &fd);
  fast_end_s_ = 1e300;
  for (int k = 1; k <= 360; ++k) {
    int y = iy + (im - 1 + k) / 12, m = (im - 1 + k) % 12 + 1;
    double dat = 0.0;
    if (eraDat(y, m, 1, 0.0, &dat) < 0) break;
    if (dat != dat_epoch_s_) {
      double m1, m2;
      eraCal2jd(y, m, 1, &m1, &m2);
      const double leap_day_start_utc_jd2 = (m1 - kJ2000Jd) + m2 - 1.0;  // 0h UTC of leap day
      // Up to that instant TAI = UTC + dat_epoch; epoch day itself is a normal day if > 0.
      const double leap_day_start_tai_jd2 = leap_day_start_utc_jd2 + dat_epoch_s_ / kSecondsPerDay;
      fast_end_s_ = (leap_day_start_tai_jd2 - tai_epoch_jd2_) * kSecondsPerDay;
      break;
    }
  }
  // Pre-1972 TAI-UTC drifts within a day; never take the fast path there.
  if (iy < 1972) fast_end_s_ = 0.0;
}

JulianDate2 MissionClock::tai(double t_s) const {
  return JulianDate2{kJ2000Jd, tai_epoch_jd2_ + t_s / kSecondsPerDay};
}

JulianDate2 MissionClock::tt(double t_s) const {
  return JulianDate2{kJ2000Jd, tai_epoch_jd2_ + (t_s + kTtMinusTai_s) / kSecondsPerDay};
}

JulianDate2 MissionClock::utc(double t_s) const {
  if (inFast(t_s)) return JulianDate2{kJ2000Jd, epoch_utc_.jd2 + t_s / kSecondsPerDay};
  const JulianDate2 a = tai(t_s);
  double u1, u2;
  if (eraTaiutc(a.jd1, a.jd2, &u1, &u2) < 0) throw InputError("eraTaiutc rejected the date");
  return j2000Split(u1, u2);
}

double MissionClock::taiMinusUtc_s(double t_s) const {
  if (inFast(t_s)) return dat_epoch_s_;
  const JulianDate2 u = utc(t_s);
  return datAtUtc(u.jd1, u.jd2);
}

JulianDate2 MissionClock::ut1(double t_s) const {
  if (inFast(t_s)) return JulianDate2{kJ2000Jd, epoch_utc_.jd2 + t_s / kSecondsPerDay};
  // eraUtcut1(utc, dut1 = 0): UT1 = TAI + (dut1 - dat), dat from the UTC date.
  const JulianDate2 a = tai(t_s);
  return JulianDate2{kJ2000Jd, a.jd2 - taiMinusUtc_s(t_s) / kSecondsPerDay};
}

JulianDate2 MissionClock::ut1Split(double t_s) const {
  if (inFast(t_s))
    return JulianDate2{epoch_utc_.jd1 + epoch_utc_day_, epoch_utc_frac_ + t_s / kSecondsPerDay};
  const JulianDate2 u = ut1(t_s);
  const double day = std::floor(u.jd2);
  return JulianDate2{u.jd1 + day, u.jd2 - day};
}

MissionClock::TtUt1 MissionClock::ttUt1(double t_s) const { return TtUt1{tt(t_s), ut1(t_s)}; }

}  // namespace vizir
