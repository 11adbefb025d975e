// The closed loop's time grid (doc/formats.md §2.6, §2.8; 000 §3.3: the control is held over each
// period): the controller acts every controller.period_s, a whole number of integration steps
// simulation.step_s. One rule, worded once, for the validator (at its JSON pointers) and for the
// closed loop given specs built in memory (core/control/closed_loop.hpp).
#pragma once

#include <optional>
#include <string>

#include "core/util/diagnostic.hpp"

namespace vizir {

/// What breaks the grid, at the key it is about.
struct SamplingProblem {
  std::string pointer;  ///< "/simulation/step_s" or "/controller/period_s"
  std::string text;
  DiagnosticCode code = DiagnosticCode::Rule;
};

/// The first problem of (step_s, period_s): either not finite and > 0, the step longer than the
/// period, or the period not a whole number of steps (to 1e-9 s); nullopt when the grid holds.
std::optional<SamplingProblem> samplingProblem(double step_s, double period_s);

/// period_s / step_s rounded; meaningful when samplingProblem(step_s, period_s) is empty.
int stepsPerPeriod(double step_s, double period_s);

/// "unknown controller kind ..." when `kind` is not a controller the closed loop has.
std::optional<std::string> controllerKindProblem(const std::string& kind);

}  // namespace vizir
