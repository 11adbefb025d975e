// Per-zone imaging quality of TDI arrays (002 §1.2, §4.2): the one definition of smear, used by
// the guidance (guidance.csv), the closed loop (sim.csv, summary.json) and every view.
//
// The camera's charge transfer is commanded by the guidance: each compensation zone moves its
// charge at the line speed matched to the longitudinal IMV at the zone's centre under the
// GUIDANCE attitude (002 §4.2: V_line = Vx(centre), line rate V_line / d, line period
// T = d / V_line, eq 1.1): commandedLineSpeeds(). The image moves as the ACTUAL attitude and rate
// make it (the guidance's own for guidance.csv, the simulated one for sim.csv). What the charge
// does not follow is the residual: along the columns Vx - V_line at the zone's centre and two
// edges, across them Vz there. Over the accumulation time m T the image drifts by residual * m T,
// i.e. residual * m / V_line pixels (Camera::smear_px; the residual is taken as constant over
// m T, 23 ms for the demo camera). 002 §1.2 requires at most 0.3-0.5 px: pass up to 0.3, marginal
// up to 0.5, else fail.
#pragma once

#include <optional>
#include <vector>

#include "core/imaging/camera.hpp"
#include "core/imaging/sight.hpp"

namespace vizir {

enum class SmearVerdict { Pass, Marginal, Fail };

constexpr double kSmearPass_px = 0.3;
constexpr double kSmearLimit_px = 0.5;

/// Pass up to kSmearPass_px, Marginal up to kSmearLimit_px, else Fail (NaN, a missed sight, too).
SmearVerdict smearVerdict(double smear_px);
/// The worse of two smears, NaN (a sight off the Earth) worst of all.
double worseSmear_px(double a_px, double b_px);
const char* verdictName(SmearVerdict v);

struct ZoneQuality {
  int array = 0, zone = 0;
  double line_speed_m_s = 0.0;   ///< the charge's speed (commanded: Vx at the zone centre)
  double line_rate_hz = 0.0;     ///< V_line / pixel
  double long_centre_m_s = 0.0;  ///< Vx(centre) - V_line (zero when the pose is the commanded one)
  double long_left_m_s = 0.0;    ///< Vx(left edge) - V_line
  double long_right_m_s = 0.0;   ///< Vx(right edge) - V_line
  double trans_max_m_s = 0.0;    ///< max |Vz| over the edges and the centre
  double smear_px = 0.0;         ///< max |residual| * m / V_line (infinite if V_line <= 0)
  SmearVerdict verdict = SmearVerdict::Pass;
};

/// Index of zone k of array a in the zone lists (every array, every zone, in order).
int zoneIndex(const Camera& camera, int array, int zone);

/// The line speed of every zone (zoneIndex order) that the guidance commands at `commanded`:
/// Vx at each zone's centre; NaN where that sight misses the Earth.
std::vector<double> commandedLineSpeeds(const Ellipsoid& earth, const Camera& camera,
                                        const CameraPose& commanded, double height_m);

/// Zone k of array a at the pose (its rate included), the charge moving at line_speed_m_s;
/// nullopt if one of its sights misses or the line speed is unknown (NaN).
std::optional<ZoneQuality> zoneQuality(const Ellipsoid& earth, const Camera& camera,
                                       const CameraPose& pose, int array, int zone,
                                       double height_m, double line_speed_m_s);

struct ImageQuality {
  std::vector<ZoneQuality> zones;  ///< every array, every zone, in order
  bool complete = true;            ///< false if some zone's sights miss the Earth
  double smear_max_px = 0.0;       ///< over all zones (NaN if not complete)
  SmearVerdict verdict = SmearVerdict::Pass;
};

/// Every zone at `pose` (the actual attitude and rate) against the commanded line speeds
/// (commandedLineSpeeds() of the guidance at the same time).
ImageQuality imageQuality(const Ellipsoid& earth, const Camera& camera, const CameraPose& pose,
                          double height_m, const std::vector<double>& line_speeds_m_s);

/// The zone of array a that contains its centre (the middle one; for an even count the one
/// just right of the centre).
inline int centreZone(const DetectorArray& a) { return a.zones / 2; }

}  // namespace vizir
