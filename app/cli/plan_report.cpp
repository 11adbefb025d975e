#include "app/cli/plan_report.hpp"

#include <algorithm>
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

namespace {

std::string prefixLines(const std::string& file, const std::string& text) {
  std::string out;
  size_t b = 0;
  while (b <= text.size()) {
    const size_t e = std::min(text.find('\n', b), text.size());
    const std::string line = text.substr(b, e - b);
    if (!out.empty()) out += '\n';
    out += line.rfind(file + ":", 0) == 0 ? line : file + ": " + line;
    b = e + 1;
  }
  return out;
}

}  // namespace

std::shared_ptr<const GuidancePlan> computePlanOf(const Mission& mission, const std::string& file,
                                                  const GuidanceOptions& options, const Progress& progress) {
  try {
    return GuidancePlan::compute(mission, options, progress);
  } catch (const NoSolutionError& e) {
    throw NoSolutionError(prefixLines(file, e.what()));
  } catch (const InputError& e) {
    throw InputError(prefixLines(file, e.what()));
  }
}

}  // namespace vizir::cli
