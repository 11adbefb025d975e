// One computation of the Targets dock (ui/targets/targets_session.hpp): its inputs and core's
// results, immutable once made. Plain data: the map's Targets layer reads it too.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "core/mission/mission.hpp"
#include "core/opportunity/opportunities.hpp"
#include "core/opportunity/target_plan.hpp"

namespace vizir::ui {

/// One computation's inputs and results.
struct TargetsRun {
  Mission mission;  ///< as it was when asked for (its targets are the ones computed)
  double t0_s = 0.0, t1_s = 0.0;
  std::vector<Opportunity> opportunities;
  std::optional<TargetPlan> plan;  ///< a Plan (its opportunities are `opportunities`)

  const std::vector<TargetSpec>& targets() const { return mission.targets; }
};

using TargetsRunPtr = std::shared_ptr<const TargetsRun>;

}  // namespace vizir::ui
