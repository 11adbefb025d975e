#include "core/telemetry/synthesizer.hpp"

#include <cmath>
#include <random>

#include "core/io/csv_writer.hpp"
#include "core/util/errors.hpp"

namespace vizir {

Telemetry synthesizeTelemetry(const std::function<TruthSample(double)>& truth,
                              const SynthOptions& o, const std::optional<JulianDate2>& epoch_utc) {
  if (!(o.period_s > 0.0) || !(o.t1_s >= o.t0_s))
    throw InputError("telemetry synthesiser: need period > 0 and t1 >= t0");
  Telemetry tm;
  tm.source = "synthesised";
  tm.epoch_utc = epoch_utc;
  std::mt19937_64 rng(o.seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  std::mt19937_64 flip_rng(o.seed ^ 0x9e3779b97f4a7c15ULL);  // flips leave the noise unchanged
  std::bernoulli_distribution coin(0.5);
  auto gauss3 = [&](double s) { return Eigen::Vector3d(s * n01(rng), s * n01(rng), s * n01(rng)); };
  const double arcsec = 3.14159265358979323846 / (180.0 * 3600.0);
  for (double t : outputTimes(o.t0_s, o.t1_s, o.period_s)) {
    bool in_gap = false;
    for (const auto& g : o.gaps_s) in_gap |= t >= g.first && t < g.second;
    if (in_gap) continue;
    const TruthSample x = truth(t);
    TelemetrySample s;
    s.t_s = t;
    if (x.r_v_eci) {
      s.has_position = s.has_velocity = true;
      s.r_eci_m = x.r_v_eci->first + gauss3(o.noise_position_m);
      s.v_eci_m_s = x.r_v_eci->second + gauss3(o.noise_velocity_m_s);
    }
    if (x.q_body_from_eci) {
      const Eigen::Vector3d e = gauss3(o.noise_attitude_arcsec * arcsec);
      const double a = e.norm();
      const Eigen::Quaterniond dq = a > 0.0 ? Eigen::Quaterniond(Eigen::AngleAxisd(a, e / a))
                                            : Eigen::Quaterniond::Identity();
      s.has_attitude = true;
      s.q_body_from_eci = (dq * *x.q_body_from_eci).normalized();
      if (o.random_sign_flips && coin(flip_rng)) s.q_body_from_eci.coeffs() = -s.q_body_from_eci.coeffs();
    }
    if (s.has_position || s.has_attitude) tm.samples.push_back(s);
  }
  return tm;
}

}  // namespace vizir
