// The spacecraft's orbit from an ephemeris file (scenario `"orbit": {"kind": "ephemeris",
// "file": "path.oem"}`): a CCSDS OEM (KVN or XML) or the telemetry CSV, read by the telemetry
// readers (core/telemetry/telemetry_file.hpp: every OEM frame turned into GCRF, times onto the
// mission's epoch) and interpolated as the replay interpolates positions
// (core/telemetry/replay.hpp, smoothing off: an ephemeris is not noisy telemetry): with velocities,
// the orbit-aware blend of two-body + J2 arcs (orbit_blend.hpp, exact at the samples); positions
// alone, the C2 cubic spline. Attitude samples in the file are ignored.
// Times outside the file's span, or in a gap of it (a step longer than 3 median steps), are
// refused with an InputError naming the file, the time and the span.
#pragma once

#include <string>

#include "core/orbit/ephemeris.hpp"
#include "core/telemetry/replay.hpp"
#include "core/time/time_scales.hpp"

namespace vizir {

class FileEphemeris final : public Ephemeris {
 public:
  /// Throws InputError (naming `path`) when it does not read or has fewer than two positions.
  FileEphemeris(const std::string& path, const MissionClock& clock);
  StateEci stateAt(double t_s) const override;
  double validFrom_s() const override { return t0_s_; }
  double validTo_s() const override { return t1_s_; }

 private:
  std::string path_;
  MissionClock clock_;
  double t0_s_ = 0.0, t1_s_ = 0.0;  ///< the positions' span (set while replay_ is built)
  TelemetryReplay replay_;
};

}  // namespace vizir
