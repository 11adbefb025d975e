// Earth constants used by the attitude disturbances (kept local to this module so it does not
// depend on the orbit code). Values: WGS-84 / IERS conventions; IGRF-13 (2020.0) dipole terms.
#pragma once

namespace vizir::earth {

constexpr double kMu_m3_s2 = 3.986004418e14;          ///< WGS-84 GM
constexpr double kRotationRate_rad_s = 7.2921158553e-5; ///< about ITRF Z (interfaces.md)
constexpr double kEquatorialRadius_m = 6378137.0;      ///< WGS-84 a
constexpr double kFlattening = 1.0 / 298.257223563;    ///< WGS-84 f
constexpr double kIgrfReferenceRadius_m = 6371200.0;   ///< IGRF "a"
// IGRF-13 main-field coefficients at epoch 2020.0, degree 1 (the tilted dipole), tesla.
constexpr double kIgrf2020_g10_T = -29404.8e-9;
constexpr double kIgrf2020_g11_T = -1450.9e-9;
constexpr double kIgrf2020_h11_T = 4652.5e-9;

}  // namespace vizir::earth
