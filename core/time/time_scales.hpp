// Time scales of a mission: UTC, TAI, TT and UT1 at t_s seconds after the scenario epoch.
//
// Conventions (doc/formats.md §1.2, binding):
//  - t_s is elapsed SI time (TAI seconds) since the epoch. A leap second inside the span is
//    therefore a real second: TAI(t) = TAI(epoch) + t exactly, and UTC(t) is recovered with the
//    TAI-UTC (ERFA eraDat) valid at that instant (eraTaiutc), so UTC steps through 23:59:60.
//  - TT = TAI + 32.184 s.
//  - UT1 is taken as UTC, i.e. UT1 - UTC = 0. It is computed as ERFA's eraUtcut1(UTC, dut1 = 0)
//    does: UT1 = TAI - (TAI-UTC), a true Julian date, not UTC's "quasi-JD" (which stretches a
//    leap-second day to 86401 s). On a day without a leap second UT1 and UTC JDs are identical;
//    at the end of a leap second the model UT1 steps back by 1 s, as UTC does.
//  - Every result is a two-part Julian date with jd1 = 2451545.0 (J2000) and
//    jd2 = days since J2000 (one double would lose ~4e-5 s).
//  - Pre-1972 epochs (drifting TAI-UTC) are handled by ERFA but were not a design target.
#pragma once

#include "core/time/utc_time.hpp"

namespace vizir {

struct MissionClock {
  /// Throws InputError when ERFA rejects the epoch (eraUtctai status < 0).
  explicit MissionClock(const JulianDate2& epoch_utc);

  JulianDate2 epochUtc() const { return epoch_utc_; }

  JulianDate2 tai(double t_s) const;
  JulianDate2 tt(double t_s) const;
  /// UTC as ERFA's quasi-JD (stretched on a leap-second day; eraD2dtf formats it).
  JulianDate2 utc(double t_s) const;
  /// UT1 with UT1 - UTC = 0 (see header comment).
  JulianDate2 ut1(double t_s) const;
  /// The same instant split as (J2000 + whole days of the epoch, day fraction + t/86400): the
  /// same date, but jd2 keeps ~1e-11 s instead of the ~1.6e-7 s of "days since J2000 + t"
  /// (the Earth rotation angle then stays smooth to 1e-15 rad between neighbouring samples,
  /// instead of jumping by 1e-11 rad, which is 4 mm/s of ECEF velocity noise in a derivative).
  JulianDate2 ut1Split(double t_s) const;
  /// TAI - UTC at the instant, s (eraDat of the UTC date; 37 s from 2017 to at least 2026).
  double taiMinusUtc_s(double t_s) const;

  /// TT and UT1 at once (the pair eraC2t06a needs); the fast path avoids eraTaiutc.
  struct TtUt1 {
    JulianDate2 tt, ut1;
  };
  TtUt1 ttUt1(double t_s) const;

 private:
  JulianDate2 epoch_utc_;
  double tai_epoch_jd2_ = 0.0;  ///< TAI at the epoch, days since J2000
  double epoch_utc_day_ = 0.0;   ///< whole days of epoch_utc_.jd2
  double epoch_utc_frac_ = 0.0;  ///< epoch_utc_.jd2 - epoch_utc_day_, exact
  double dat_epoch_s_ = 0.0;    ///< TAI - UTC at the epoch
  /// [0, fast_end_s_) holds no leap-second day: there UTC = UT1 = TAI - dat_epoch exactly.
  double fast_end_s_ = 0.0;
  bool inFast(double t_s) const { return t_s >= 0.0 && t_s < fast_end_s_; }
};

}  // namespace vizir
