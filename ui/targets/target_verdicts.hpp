// One verdict per target for the map and the dock's list, read off core's results (nothing
// computed here): after a Plan, "planned" or "not planned" (core's reason); after the
// opportunities alone, the best of the target's windows (ok, then smear over 0.5 px, then too
// curved), "no window" when it has none (never within reach in daylight) or none with an answer.
#pragma once

#include <QColor>
#include <QString>
#include <vector>

#include "ui/targets/targets_run.hpp"

namespace vizir::ui {

enum class TargetVerdict { NotComputed, Ok, Smear, TooCurved, NotPlanned };

struct TargetStatus {
  TargetVerdict verdict = TargetVerdict::NotComputed;
  QString text;    ///< short: "ok", "planned, 5997 s", "smear over 0.5 px", "not planned", "no window"
  QString detail;  ///< the text with core's reason ("not planned: no window it can be imaged in: ...")
  int windows = 0;
};

/// A window's verdict (core's) as the map and the list colour it; no answer is "not planned".
TargetVerdict verdictOf(OpportunityVerdict v);

/// For each target of `run` (none: every one NotComputed, `n_targets` of them).
std::vector<TargetStatus> targetStatuses(const TargetsRun* run, size_t n_targets);

/// The map's and the dock's colour of a verdict: green ok, amber smear, magenta too curved,
/// grey not planned, white not computed.
QColor verdictColour(TargetVerdict v);
QString verdictName(TargetVerdict v);

}  // namespace vizir::ui
