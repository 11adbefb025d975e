#include "core/orbit/file_ephemeris.hpp"

#include <algorithm>
#include <cstdio>
#include <limits>

#include "core/telemetry/telemetry_file.hpp"
#include "core/util/errors.hpp"

namespace vizir {
namespace {

/// The position samples of `path`'s telemetry on the mission's epoch, attitudes dropped.
Telemetry positionsOf(const std::string& path, const MissionClock& clock) {
  Telemetry tm = readTelemetryFile(path, clock.epochUtc());
  std::vector<TelemetrySample> kept;
  for (TelemetrySample s : tm.samples)
    if (s.has_position) {
      s.has_attitude = false;
      s.attitude_frame = -1;
      kept.push_back(s);
    }
  if (kept.size() < 2)
    throw InputError(path + ": " + std::to_string(kept.size()) +
                     " position samples: an orbit ephemeris needs at least two (a CCSDS OEM or the "
                     "telemetry CSV's r_eci columns)");
  tm.samples = std::move(kept);
  tm.attitude_frames.clear();
  tm.covariances.clear();
  return tm;
}

ReplayOptions ephemerisOptions() {
  ReplayOptions o;
  o.smooth = false;
  return o;
}

}  // namespace

FileEphemeris::FileEphemeris(const std::string& path, const MissionClock& clock)
    : path_(path), clock_(clock), replay_([&] {
        const Telemetry tm = positionsOf(path, clock);
        t0_s_ = std::numeric_limits<double>::infinity();
        t1_s_ = -t0_s_;
        for (const TelemetrySample& s : tm.samples) {
          t0_s_ = std::min(t0_s_, s.t_s);
          t1_s_ = std::max(t1_s_, s.t_s);
        }
        return TelemetryReplay::build(tm, ephemerisOptions());
      }()) {}

StateEci FileEphemeris::stateAt(double t_s) const {
  const ReplaySample s = replay_.at(t_s);
  if (s.has_position) return s.eci;
  auto utc = [&](double t) { return formatUtcIso8601(clock_.utc(t)); };
  char buf[512];
  if (t_s < t0_s_ || t_s > t1_s_)
    std::snprintf(buf, sizeof buf,
                  "%s: the orbit is needed at t = %.3f s (%s), outside the ephemeris's span %s to %s "
                  "(t = %.3f to %.3f s from the mission epoch)",
                  path_.c_str(), t_s, utc(t_s).c_str(), utc(t0_s_).c_str(), utc(t1_s_).c_str(), t0_s_,
                  t1_s_);
  else
    std::snprintf(buf, sizeof buf,
                  "%s: the orbit is needed at t = %.3f s (%s), in a gap of the ephemeris (no samples "
                  "close enough on both sides)",
                  path_.c_str(), t_s, utc(t_s).c_str());
  throw InputError(buf);
}

}  // namespace vizir
