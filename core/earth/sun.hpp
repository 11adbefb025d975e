// Direction of the Sun from the Earth's centre in ECI (GCRF), from ERFA eraEpv00 (VSOP2000-fit
// Earth ephemeris, ~5e-7 rad; argument TDB, here TT: they differ by < 2 ms). Geometric
// direction: annual aberration and light time (each ~20.5") are neglected: error ~1e-4 rad,
// irrelevant for RAAN/LTAN and lighting. BCRS and GCRS axes coincide (both ICRS-aligned, no rotation).
#pragma once

#include <Eigen/Core>

#include "core/time/utc_time.hpp"

namespace vizir {

/// Unit vector Earth -> Sun in GCRF axes at TT.
Eigen::Vector3d sunDirectionEci(const JulianDate2& tt);

/// Right ascension of that direction, rad in [0, 2 pi).
double sunRightAscension_rad(const JulianDate2& tt);

}  // namespace vizir
