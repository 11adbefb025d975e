#include "app/cli/simulate_mc.hpp"

#include <cmath>
#include <iostream>

#include "app/cli/plan_report.hpp"
#include "app/cli/progress_printer.hpp"
#include "core/mission/mission_limits.hpp"
#include "core/simulation/monte_carlo_csv.hpp"
#include "core/util/errors.hpp"

namespace vizir::cli {

std::set<std::string> simulateValueOptions() {
  return {"out", "step", "route", "summary", "monte-carlo", "seed", "shard", "threads",
          "inertia-spread", "attitude-spread-deg", "rate-spread-deg-s", "density-spread",
          "format", "telemetry", "period-s", "noise-position-m", "noise-velocity-m-s",
          "noise-attitude-arcsec", "gaps"};
}

std::string monteCarloUsage() {
  const MonteCarloSpread d;
  return "Monte Carlo: --monte-carlo N runs N simulations of every route (figures only); run k\n"
         "draws from seed S + k (--seed S, default 1), so --shard i/n (0 <= i < n) runs the runs\n"
         "k with k % n == i, the same runs on any machine; `vizir-cli mc-merge` joins shards.\n"
         "Spreads (1 sigma; normal draws):\n"
         "  --inertia-spread F       controller inertia error, fraction of each principal\n"
         "                           moment [" + std::to_string(d.inertia_error_fraction) + "]\n"
         "  --attitude-spread-deg A  initial attitude error per axis, added to the scenario's [" +
         std::to_string(d.attitude_error_deg) + "]\n"
         "  --rate-spread-deg-s R    initial rate error per axis [" + std::to_string(d.rate_error_deg_s) + "]\n"
         "  --density-spread S       sigma of ln(atmosphere density scale) [" + std::to_string(d.density_log_sigma) + "]\n"
         "--threads T (default: all cores). --out runs.csv: one row per run (README); --summary\n"
         "percentiles.json: mean, min, p50, p90, p95, p99, max of each figure (stdout if absent).\n";
}

int runMonteCarlo(const Args& args, const Mission& mission, const GuidanceOptions& goptions,
                  RunFiles& files, const std::string& out_path) {
  const long n = args.integer("monte-carlo", 0, 1, 1000000);
  const std::uint64_t seed = static_cast<std::uint64_t>(args.integer("seed", 1, 0, 2147483647));
  auto [shard, shards] = args.shard("shard");
  MonteCarloSpread spread;
  spread.inertia_error_fraction = args.number("inertia-spread", spread.inertia_error_fraction, 0.0, 0.5);
  spread.attitude_error_deg = args.number("attitude-spread-deg", spread.attitude_error_deg, 0.0, 90.0);
  spread.rate_error_deg_s = args.number("rate-spread-deg-s", spread.rate_error_deg_s, 0.0, 10.0);
  spread.density_log_sigma = args.number("density-spread", spread.density_log_sigma, 0.0, 3.0);
  const int threads = args.integer("threads", 0, 0, 1024);
  if (args.has("step")) throw InputError("option --step: not used with --monte-carlo (figures only)");
  const Progress progress = terminalProgress("simulate");
  const auto plan = computePlanOf(mission, args.positional()[0], goptions, progress);
  const double steps = (plan->routes().back().t1_s - plan->routes().front().t0_s) / mission.simulation.step_s;
  const double runs = std::ceil(double(n) / shards);
  if (runs * steps > kMaxMonteCarloSteps)
    throw InputError("option --monte-carlo: " + std::to_string(static_cast<long long>(runs)) + " runs of " +
                     std::to_string(static_cast<long long>(steps)) + " steps each are beyond the limit of " +
                     std::to_string(static_cast<long long>(kMaxMonteCarloSteps)) +
                     " steps (README, Limits): split the study with --shard i/n");
  MonteCarloStudy study;
  study.n_runs = n;
  study.base_seed = seed;
  study.runs = runMonteCarlo(mission, *plan, spread, n, seed, shard, shards, threads, progress);
  writeMonteCarloCsv(files.stream(out_path), study);
  const std::string percentiles = monteCarloPercentilesJson(study.runs);
  if (const auto summary = args.value("summary")) files.write(*summary, percentiles);
  files.commit();
  endProgress();
  if (!args.has("summary")) std::cout << percentiles;
  return 0;
}

}  // namespace vizir::cli
