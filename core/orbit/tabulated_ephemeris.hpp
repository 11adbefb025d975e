// An ephemeris given by samples (t, r, v[, a]) in ECI, e.g. GNSS telemetry or a CCSDS OEM.
// Between samples: quintic Hermite on (r, v, a) when every sample has an acceleration, else
// cubic Hermite on (r, v) (core/math/hermite.hpp). With the cubic, a = the cubic's second
// derivative: continuous within an interval, not across samples. Noise is not smoothed here
// (that is the sliding least-squares step of 001, core/telemetry). Valid on [t_first, t_last].
#pragma once

#include <vector>

#include "core/orbit/ephemeris.hpp"

namespace vizir {

struct EphemerisSample {
  double t_s = 0.0;
  StateEci state;  ///< a_m_s2 used only if `has_acceleration` is set for every sample
  bool has_acceleration = false;
};

class TabulatedEphemeris final : public Ephemeris {
 public:
  /// At least two samples with strictly increasing times, else InputError.
  explicit TabulatedEphemeris(std::vector<EphemerisSample> samples);
  StateEci stateAt(double t_s) const override;
  double validFrom_s() const override { return samples_.front().t_s; }
  double validTo_s() const override { return samples_.back().t_s; }
  bool quintic() const { return quintic_; }

 private:
  std::vector<EphemerisSample> samples_;
  bool quintic_ = false;
};

}  // namespace vizir
