// The camera: focal length, required image speed, pixel pitch, TDI stages and the detector
// arrays' working parts in the focal plane (002 §1.2-1.3, §4.2), in SI units.
//
// An array is centred at focal coordinates (x, z) and runs along z (its rows) over +-lambda; the
// charge moves along x (the columns) at the line period T = d / V* (002 eq 1.1). A compensation
// zone is an equal share of the array with its own transfer rate, matched to the IMV at its
// centre (002 §4.2, fig 4.1). Smear during the accumulation time m T, in pixels, is the residual
// IMV times m T / d, T = d / V_line the zone's line period: residual * m / V_line (002 §1.2,
// doc/models.md §3; the requirement is 0.3-0.5 px). core/imaging/image_quality.hpp applies it.
#pragma once

#include <string>
#include <vector>

#include "core/imaging/image_motion.hpp"
#include "core/imaging/camera_spec.hpp"

namespace vizir {

struct DetectorArray {
  std::string name;
  FocalPoint centre;
  double half_length_m = 0.0;
  int zones = 1;
  FocalPoint left() const { return {centre.x_m, centre.z_m - half_length_m}; }   ///< z - lambda
  FocalPoint right() const { return {centre.x_m, centre.z_m + half_length_m}; }  ///< z + lambda
  /// Centre of compensation zone k (0-based, from the left edge).
  FocalPoint zoneCentre(int k) const;
  /// Edges of zone k: (left, right).
  std::pair<FocalPoint, FocalPoint> zoneEdges(int k) const;
  /// The zone a point of the array's line lies in (clamped to [0, zones - 1]).
  int zoneOf(const FocalPoint& fp) const;
};

struct Camera {
  double focal_length_m = 6.0;
  double image_speed_m_s = 0.05;  ///< V*, the required longitudinal image speed
  double pixel_m = 9e-6;
  int tdi_stages = 128;
  std::vector<DetectorArray> arrays;

  static Camera fromSpec(const CameraSpec& spec);
  double linePeriod_s() const { return pixel_m / image_speed_m_s; }       ///< 002 eq 1.1
  double accumulationTime_s() const { return tdi_stages * linePeriod_s(); }
  /// Smear in pixels over the accumulation time m T of charge moving at line_speed_m_s
  /// (T = d / V_line, 002 eq 1.1): |residual| m T / d = |residual| m / V_line; infinite when the
  /// charge does not move forward (V_line <= 0). The one definition of smear (image_quality.hpp).
  double smear_px(double residual_m_s, double line_speed_m_s) const;
};

}  // namespace vizir
