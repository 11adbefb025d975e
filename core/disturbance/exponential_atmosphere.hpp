// Exponential atmosphere, rho(h) = rho0 exp(-(h - h0)/H) on the band [h0, h1) that contains h.
// Table: D.A. Vallado, "Fundamentals of Astrodynamics and Applications", 4th ed., 2013,
// Table 8-4 (from CIRA-72 below 25 km / US Standard Atmosphere 1976), 0 .. 1000 km; above
// 1000 km the last band is extended. Seed 000 §3.2 only says rho_atm (no model): this is ours.
#pragma once

namespace vizir {

/// Density (kg/m^3) at altitude (m) above the ellipsoid; 1.225 below 0 m.
double exponentialAtmosphereDensity_kg_m3(double altitude_m);

/// Approximate geodetic altitude from an ECEF (or ECI: the formula uses only |r| and z) position:
/// |r| - a (1 - f sin^2(phi')) with phi' the geocentric latitude (error below ~20 m in LEO,
/// negligible for a density model with 50-70 km scale heights).
double approximateAltitude_m(double r_norm_m, double z_m);

}  // namespace vizir
