#include "app/gui/export_files.hpp"

#include <cstdio>
#include <exception>

#include "core/planning/plan_output.hpp"
#include "core/util/errors.hpp"
#include "ui/report/report_writer.hpp"

namespace vizir::gui {
namespace {

void printErr(const std::string& s) {
  std::fputs((s + "\n").c_str(), stderr);
  std::fflush(stderr);
}

}  // namespace

int exportComputation(const vizir::ui::ComputeResultPtr& result, const QString& mission_path,
                      const QString& dir) {
  const std::string file = mission_path.toStdString();
  if (!result || !result->computation) {
    if (result)
      for (const std::string& e : result->errors) printErr(file + ": " + e);
    printErr("vizir: --export: the mission has no computation to export");
    return 2;
  }
  const MissionPlan& c = *result->computation;
  for (const std::string& w : c.warnings()) printErr("vizir: --export: warning: " + file + ": " + w);
  for (const PlannedRoute& r : c.routes)
    if (!r.error.empty()) printErr("vizir: --export: warning: " + file + ": " + r.error + " (left out)");
  try {
    writeMissionFiles(c, dir.toStdString(), kDefaultGuidanceStep_s);
  } catch (const InputError& e) {
    printErr("vizir: --export: " + file + ": " + e.what());
    return 2;
  } catch (const std::exception& e) {
    printErr(std::string("vizir: --export: ") + e.what());
    return 1;
  }
  return 0;
}

int exportReport(const vizir::ui::ComputeResultPtr& result, const QString& mission_path, const QString& dir,
                 long monte_carlo_runs, unsigned long long seed) {
  const std::string file = mission_path.toStdString();
  if (result)
    for (const std::string& e : result->errors) printErr("vizir: --report: warning: " + file + ": " + e);
  vizir::ui::ReportOptions options;
  options.monte_carlo_runs = monte_carlo_runs;
  options.seed = seed;
  Progress progress;
  progress.report = [](double fraction, const std::string& stage) {
    std::fprintf(stderr, "report: %3.0f%% %s\n", 100.0 * fraction, stage.c_str());
  };
  try {
    vizir::ui::writeReport(result, file, dir.toStdString(), options, progress);
  } catch (const InputError& e) {
    printErr("vizir: --report: " + std::string(e.what()));
    return 2;
  } catch (const std::exception& e) {
    printErr(std::string("vizir: --report: ") + e.what());
    return 1;
  }
  std::fprintf(stdout, "%s/report.html\n%s/report.pdf\n", dir.toStdString().c_str(), dir.toStdString().c_str());
  return 0;
}

}  // namespace vizir::gui
