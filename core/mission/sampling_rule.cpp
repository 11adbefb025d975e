#include "core/mission/sampling_rule.hpp"

#include <cmath>

#include "core/mission/json_reader.hpp"

namespace vizir {

std::optional<SamplingProblem> samplingProblem(double step_s, double period_s) {
  using mission_detail::numberText;
  for (const auto& [pointer, x] : {std::pair{"/simulation/step_s", step_s}, std::pair{"/controller/period_s", period_s}})
    if (!std::isfinite(x)) return SamplingProblem{pointer, "number is not finite", DiagnosticCode::NotFinite};
    else if (!(x > 0.0))
      return SamplingProblem{pointer, "must be > 0, got " + numberText(x), DiagnosticCode::NotPositive};
  if (step_s > period_s)
    return SamplingProblem{"/simulation/step_s", "step " + numberText(step_s) +
                                                     " s is longer than the control period "
                                                     "controller.period_s = " + numberText(period_s) + " s"};
  if (std::abs(period_s - stepsPerPeriod(step_s, period_s) * step_s) > 1e-9)
    return SamplingProblem{"/controller/period_s", "control period " + numberText(period_s) +
                                                       " s is not a whole number of integration steps "
                                                       "simulation.step_s = " + numberText(step_s) + " s"};
  return std::nullopt;
}

int stepsPerPeriod(double step_s, double period_s) {
  return static_cast<int>(std::lround(period_s / step_s));
}

std::optional<std::string> controllerKindProblem(const std::string& kind) {
  if (kind == "pd_lyapunov") return std::nullopt;
  return "unknown controller kind \"" + kind + "\" (expected pd_lyapunov)";
}

}  // namespace vizir
