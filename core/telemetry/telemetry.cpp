#include "core/telemetry/telemetry.hpp"

#include "core/telemetry/telemetry_time.hpp"

namespace vizir {

Telemetry mergeTelemetry(Telemetry a, const Telemetry& b) {
  double shift = 0.0;
  if (!a.epoch_utc) a.epoch_utc = b.epoch_utc;
  else if (b.epoch_utc)
    shift = secondsBetween(taiFromUtc(*a.epoch_utc), taiFromUtc(*b.epoch_utc));
  const int frame_offset = static_cast<int>(a.attitude_frames.size());
  a.attitude_frames.insert(a.attitude_frames.end(), b.attitude_frames.begin(), b.attitude_frames.end());
  for (TelemetrySample s : b.samples) {
    s.t_s += shift;
    if (s.attitude_frame >= 0) s.attitude_frame += frame_offset;
    a.samples.push_back(s);
  }
  a.source += " + " + b.source;
  return a;
}

}  // namespace vizir
