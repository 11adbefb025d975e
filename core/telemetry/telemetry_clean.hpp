// First replay step: the position and the attitude samples of a telemetry as two time series,
// checked and reported ("nothing silently"): samples with NaN or infinite values
// are dropped; out-of-order times are sorted; a repeated time keeps its first sample (a
// conflicting repeat is reported as such); a non-unit quaternion is normalised (a zero one
// dropped); quaternion signs are made continuous (q and -q are the same attitude).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "core/frames/state.hpp"
#include "core/telemetry/telemetry.hpp"

namespace vizir {

/// What a replay event reports: the field the summaries and the tests read (the message is for
/// people and may be reworded).
enum class ReplayEventKind {
  Dropped,       ///< a NaN, infinite (or zero quaternion) sample dropped
  NoVelocity,    ///< some positions without velocity: velocities taken from the spline
  OutOfOrder,    ///< samples out of time order, sorted
  Duplicate,     ///< a repeated time with the same sample, dropped
  Conflict,      ///< a repeated time with a different sample, the first kept
  NotUnit,       ///< quaternions not of unit norm, normalised
  SignFlips,     ///< quaternion sign flips made continuous
  Gap,           ///< a gap longer than the limit, left empty
  LoneSample,    ///< a sample alone between gaps, not replayed
  Outlier,       ///< a sample rejected by the smoothing
};

struct ReplayEvent {
  double t_s = 0.0;
  int line = 0;  ///< source line, 0 when not from one line
  std::string message;
  bool whole_series = false;  ///< a summary over the block (t_s, line unused)
  ReplayEventKind kind = ReplayEventKind::Dropped;
  size_t count = 1;  ///< samples (or pairs, for sign flips) the event stands for
};

struct PositionSeries {
  std::vector<double> t_s;
  std::vector<StateRvEci> x;  ///< r, v (v zero when !velocity)
  std::vector<int> line;
  bool velocity = true;     ///< every sample has a velocity
};

struct AttitudeSeries {
  std::vector<double> t_s;
  std::vector<Eigen::Quaterniond> q_body_from_eci;
  std::vector<int> line;
};

PositionSeries cleanPositions(const Telemetry& tm, std::vector<ReplayEvent>& events);
AttitudeSeries cleanAttitudes(const Telemetry& tm, std::vector<ReplayEvent>& events);

}  // namespace vizir
