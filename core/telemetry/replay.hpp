// Telemetry replay (001 "animation", doc/models.md): telemetry in, a continuous motion out that a
// GUI or the CLI samples at any time t. Steps: clean (telemetry_clean.hpp) -> cut each block
// into runs at gaps longer than max_gap_s -> smooth each run (telemetry_smoothing.hpp, with
// smooth = true) -> interpolate: positions with velocities by the orbit-aware blend
// (orbit_blend.hpp), positions alone by the C2 cubic spline, attitudes by the MRP spline
// (attitude_spline.hpp). The attitudes must be the spacecraft body's (attitude_frame.hpp:
// build() refuses a camera or other frame's). Immutable once built; at() is const and thread-safe.
// Each sample also carries what a view of the replay needs: the orbital frame of 002 §2.1.4 by
// TRIAD from the replayed r, v (core/frames/orbital_frame.hpp, as 001 derives it from GNSS), and,
// when the telemetry has an epoch, the Sun (core/earth/sun.hpp, geocentric: its parallax from
// LEO is < 5e-5 rad) and the Moon (core/earth/moon.hpp, seen FROM the spacecraft: ~1 deg of
// parallax at LEO) as unit vectors in ECI and in the orbital frame.
#pragma once

#include <optional>
#include <vector>

#include "core/math/cubic_spline.hpp"
#include "core/telemetry/attitude_spline.hpp"
#include "core/telemetry/orbit_blend.hpp"
#include "core/telemetry/replay_sky.hpp"
#include "core/telemetry/telemetry.hpp"
#include "core/telemetry/telemetry_clean.hpp"
#include "core/telemetry/telemetry_smoothing.hpp"
#include "core/time/time_scales.hpp"
#include "core/util/progress.hpp"

namespace vizir {

struct ReplayOptions {
  bool smooth = true;                ///< --smooth auto (001's sliding least squares) or none
  std::optional<double> max_gap_s;   ///< default: 3 median sampling periods, per block
  SmoothingOptions smoothing;
  /// Earth's pole for J2 in ECI (default: the CIP at the epoch when it is known, else ECI Z).
  std::optional<Eigen::Vector3d> pole_eci;
  /// The Sun and Moon from a table over each position run sampled every 60 s or denser
  /// (replay_sky.hpp: a series call every 600 s / 60 s instead of one a sample, what a dense
  /// output over days needs). It differs from the
  /// series called at each t by the latter's own jitter (its time argument, days since J2000,
  /// resolves 1.6e-7 s: 1e-14 rad RMS for the Sun, 1.2e-13 rad for the Moon, at most 6e-14 and
  /// 9e-13 over a day at 1 Hz); the table is smooth. Default: the series at each t.
  bool sky_table = false;
  /// 1: the positions, then the attitudes, on the calling thread; otherwise the attitudes on a
  /// second thread meanwhile (the same replay; progress still reported from the calling thread).
  int threads = 0;
  /// Reported as the build goes (stages "cleaning", "positions", "attitudes"); its cancel flag
  /// makes build() throw Cancelled.
  Progress progress;
};

struct ReplaySample {
  double t_s = 0.0;
  bool has_position = false, has_attitude = false;  ///< false: the block is absent or in a gap
  bool gap = false;  ///< t lies in a gap of a block that the telemetry has
  StateEci eci;
  AttitudeKinematicState attitude;
  /// has_position and r x v != 0: the orbital frame (X_o forward, Y_o radial, Z_o = -normal).
  bool has_orbital_frame = false;
  Eigen::Quaterniond q_orbital_from_eci = Eigen::Quaterniond::Identity();
  /// An epoch (for the Sun) and has_orbital_frame (for the Moon from the spacecraft and the
  /// orbital axes): unit directions.
  bool has_sky = false;
  Eigen::Vector3d sun_eci = Eigen::Vector3d::Zero(), moon_eci = Eigen::Vector3d::Zero();
  Eigen::Vector3d sun_orbital = Eigen::Vector3d::Zero(), moon_orbital = Eigen::Vector3d::Zero();
};

/// What the replay found per block.
struct ReplayBlockSummary {
  size_t samples = 0, outliers = 0, runs = 0;
  double period_s = 0.0, max_gap_s = 0.0;
  bool smoothed = false;
};

class TelemetryReplay {
 public:
  static TelemetryReplay build(const Telemetry& tm, const ReplayOptions& options = {});
  /// The same, releasing tm's samples once they are cleaned (the memory of a long file).
  static TelemetryReplay build(Telemetry&& tm, const ReplayOptions& options = {});

  ReplaySample at(double t_s) const;
  double t0_s() const { return t0_; }
  double t1_s() const { return t1_; }
  const std::optional<JulianDate2>& epochUtc() const { return epoch_utc_; }
  const std::vector<ReplayEvent>& events() const { return events_; }
  const ReplayBlockSummary& positionSummary() const { return pos_summary_; }
  const ReplayBlockSummary& attitudeSummary() const { return att_summary_; }

 private:
  static TelemetryReplay build(const Telemetry& tm, std::vector<TelemetrySample>* release,
                               const ReplayOptions& options);
  struct PositionRun {
    OrbitBlend blend;     ///< with velocities
    CubicSpline3 spline;  ///< positions only
    SkyTable sky;         ///< the Sun and Moon over the run (options.sky_table), or empty
    double t0 = 0.0, t1 = 0.0;
  };
  struct AttitudeRun {
    AttitudeSpline spline;
    double t0 = 0.0, t1 = 0.0;
  };
  std::optional<JulianDate2> epoch_utc_;
  std::optional<MissionClock> clock_;  ///< of epoch_utc_, for the Sun and Moon
  std::vector<PositionRun> pos_runs_;
  std::vector<AttitudeRun> att_runs_;
  bool has_pos_ = false, has_att_ = false;
  double t0_ = 0.0, t1_ = 0.0;
  std::vector<ReplayEvent> events_;
  ReplayBlockSummary pos_summary_, att_summary_;
};

}  // namespace vizir
