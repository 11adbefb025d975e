// What a view of the telemetry shows at one time (Qt-free, plain data): the replayed state
// (position, attitude, orbital frame, Sun and Moon, core/telemetry/replay.hpp) and how far it is
// from the plan's guidance there (core/replay/replay_discrepancy.hpp). The side-by-side 3D
// views read this; the Telemetry dock plots the discrepancies over time.
#pragma once

#include "core/telemetry/replay.hpp"
#include "core/replay/replay_discrepancy.hpp"

namespace vizir::ui {

struct TelemetryViewState {
  bool loaded = false;  ///< false: no telemetry (the rest is default)
  ReplaySample sample;
  Discrepancy vs_plan;  ///< has_* false where the plan has no guidance
};

}  // namespace vizir::ui
