// The Moon's geocentric position in ECI (GCRS), from ERFA eraMoon98 (Meeus' simplified ELP2000-82,
// 1998: ~10" in longitude, ~3" in latitude, ~10 km in distance over 1900-2100; argument TT).
// Geometric (no light time: 1.3 s of lunar motion, ~0.7"). At LEO the Moon's parallax is ~1 deg,
// so directions from a spacecraft use moonDirectionFrom().
#pragma once

#include <Eigen/Core>

#include "core/time/utc_time.hpp"

namespace vizir {

/// Earth centre -> Moon in GCRF axes, m, at TT.
Eigen::Vector3d moonPositionEci_m(const JulianDate2& tt);

/// Unit vector from the point r_eci_m (e.g. the spacecraft) to the Moon, GCRF axes.
Eigen::Vector3d moonDirectionFrom(const Eigen::Vector3d& r_eci_m, const JulianDate2& tt);

}  // namespace vizir
