// What `opportunities` and `plan` read: the scenario, its targets (from --targets
// T.geojson, else the scenario's "targets" section) and the span --from T0 --to T1 (seconds from
// the epoch, within README's Limits).
#pragma once

#include <string>
#include <vector>

#include "app/cli/command.hpp"
#include "core/io/run_files.hpp"
#include "core/mission/mission.hpp"

namespace vizir::cli {

struct TargetsInput {
  std::string scenario_file;
  Mission mission;
  std::vector<TargetSpec> targets;
  double t0_s = 0.0, t1_s = 0.0;
};

/// Declares the inputs in `files` (before the outputs) and reads them; InputError naming the file
/// and field, or the option.
TargetsInput readTargetsInput(const Args& args, RunFiles& files, const std::string& command);

}  // namespace vizir::cli
