#include "app/cli/plan_report.hpp"

#include <iostream>

#include "core/util/errors.hpp"

namespace vizir::cli {

void reportPlan(const MissionPlan& plan, const std::string& file, bool keep_going,
                const std::string& command) {
  for (const std::string& w : plan.warnings())
    std::cerr << "vizir-cli " << command << ": warning: " << file << ": " << w << "\n";
  std::string refused;
  for (const PlannedRoute& r : plan.routes)
    if (r.requested && !r.error.empty()) refused += (refused.empty() ? "" : "\n") + file + ": " + r.error;
  if (!plan.simulation_error.empty()) throw InputError(file + ": " + plan.simulation_error);
  if (refused.empty()) return;
  if (!keep_going || !plan.plan) {
    if (keep_going) refused += "\n" + file + ": /routes: no route has an answer";
    throw InputError(refused);
  }
  for (const PlannedRoute& r : plan.routes)
    if (r.requested && !r.error.empty())
      std::cerr << "vizir-cli " << command << ": warning: " << file << ": " << r.error
                << " (left out, --keep-going)\n";
}

}  // namespace vizir::cli
