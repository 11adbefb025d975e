#include "core/orbit/tabulated_ephemeris.hpp"

#include <algorithm>
#include <string>

#include "core/math/hermite.hpp"
#include "core/util/errors.hpp"

namespace vizir {

TabulatedEphemeris::TabulatedEphemeris(std::vector<EphemerisSample> samples)
    : samples_(std::move(samples)) {
  if (samples_.size() < 2) throw InputError("tabulated ephemeris: need at least two samples");
  quintic_ = true;
  for (size_t i = 0; i < samples_.size(); ++i) {
    quintic_ = quintic_ && samples_[i].has_acceleration;
    if (i > 0 && !(samples_[i].t_s > samples_[i - 1].t_s))
      throw InputError("tabulated ephemeris: sample times must increase strictly (sample " +
                       std::to_string(i) + ")");
  }
}

StateEci TabulatedEphemeris::stateAt(double t_s) const {
  if (!(t_s >= validFrom_s() && t_s <= validTo_s()))
    throw InputError("tabulated ephemeris: t = " + std::to_string(t_s) + " s outside the table");
  auto it = std::upper_bound(samples_.begin(), samples_.end(), t_s,
                             [](double t, const EphemerisSample& s) { return t < s.t_s; });
  size_t i1 = static_cast<size_t>(it - samples_.begin());
  if (i1 >= samples_.size()) i1 = samples_.size() - 1;
  const size_t i0 = i1 - 1;
  const StateEci& a = samples_[i0].state;
  const StateEci& b = samples_[i1].state;
  const double h = samples_[i1].t_s - samples_[i0].t_s, s = t_s - samples_[i0].t_s;
  const Hermite3d p = quintic_ ? quinticHermite(a.r_m, a.v_m_s, a.a_m_s2, b.r_m, b.v_m_s,
                                                b.a_m_s2, h, s)
                               : cubicHermite(a.r_m, a.v_m_s, b.r_m, b.v_m_s, h, s);
  return StateEci{p.p, p.dp, p.ddp};
}

}  // namespace vizir
