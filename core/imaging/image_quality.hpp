// Per-zone imaging quality of TDI arrays (002 §1.2, §4.2).
//
// Each compensation zone of an array moves its charge at the line speed matched to the
// longitudinal IMV at the zone's centre (002 §4.2: V_line = Vx(centre), line rate V_line / d,
// line period T = d / V_line, eq 1.1). What the charge cannot follow is the residual: along the
// columns Vx(edge) - V_line at the zone's two edges, across them Vz at the edges and the centre.
// Over the accumulation time m T the image drifts by residual * m T, i.e. residual * m / V_line
// pixels. 002 §1.2 requires at most 0.3-0.5 px: pass up to 0.3, marginal up to 0.5, else fail.
#pragma once

#include <optional>
#include <vector>

#include "core/imaging/camera.hpp"
#include "core/imaging/sight.hpp"

namespace vizir {

enum class SmearVerdict { Pass, Marginal, Fail };

constexpr double kSmearPass_px = 0.3;
constexpr double kSmearLimit_px = 0.5;

SmearVerdict smearVerdict(double smear_px);
const char* verdictName(SmearVerdict v);

struct ZoneQuality {
  int array = 0, zone = 0;
  double line_speed_m_s = 0.0;   ///< Vx at the zone centre
  double line_rate_hz = 0.0;     ///< V_line / pixel
  double long_left_m_s = 0.0;    ///< Vx(left edge) - V_line
  double long_right_m_s = 0.0;   ///< Vx(right edge) - V_line
  double trans_max_m_s = 0.0;    ///< max |Vz| over the edges and the centre
  double smear_px = 0.0;         ///< max residual * m / V_line (infinite if V_line <= 0)
  SmearVerdict verdict = SmearVerdict::Pass;
};

/// Zone k of array a at the pose (its rate included); nullopt if one of its sights misses.
std::optional<ZoneQuality> zoneQuality(const Ellipsoid& earth, const Camera& camera,
                                       const CameraPose& pose, int array, int zone,
                                       double height_m);

struct ImageQuality {
  std::vector<ZoneQuality> zones;  ///< every array, every zone, in order
  bool complete = true;            ///< false if some zone's sights miss the Earth
  double smear_max_px = 0.0;       ///< over all zones (NaN if not complete)
  SmearVerdict verdict = SmearVerdict::Pass;
};

ImageQuality imageQuality(const Ellipsoid& earth, const Camera& camera, const CameraPose& pose,
                          double height_m);

/// The zone of array a that contains its centre (the middle one; for an even count the one
/// just right of the centre).
inline int centreZone(const DetectorArray& a) { return a.zones / 2; }

}  // namespace vizir
