// Monte Carlo over the closed loop (doc/formats.md §4.7). Run k of a study with base seed S draws,
// from its own generator seeded with S + k (so any share of the runs, on any machine, in any
// order, gives the same runs):
//   - the controller's inertia error: a diagonal dJ_ii = J_ii inertia_error_fraction N(0, 1)
//     added to disturbances.inertia_error_kg_m2 (the controller believes J - dJ);
//   - the initial attitude error (deg) and rate error (deg/s) per body axis: the scenario's
//     plus attitude_error_deg N(0, 1) and rate_error_deg_s N(0, 1);
//   - the atmosphere density: the model's times exp(density_log_sigma N(0, 1)) (log-normal).
// N(0, 1) from the Box-Muller transform on a splitmix64 stream: the same numbers on every
// platform and compiler (std::normal_distribution is not portable). The whole plan is simulated
// in one loop through the slews (figures only, simulatePlan); a run's figures are
// missionFigures(): maxima over the imaging routes, saturated_fraction over all the time. A run whose draw is
// not physical (J - dJ not a valid inertia) or whose simulation has no answer is recorded as
// failed with its message, and left out of the percentiles.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/guidance/guidance_plan.hpp"
#include "core/mission/mission.hpp"
#include "core/util/progress.hpp"

namespace vizir {

struct MonteCarloSpread {
  double inertia_error_fraction = 0.05;  ///< 1 sigma, relative to each principal moment
  double attitude_error_deg = 0.1;       ///< 1 sigma per axis
  double rate_error_deg_s = 0.01;        ///< 1 sigma per axis
  double density_log_sigma = 0.3;        ///< 1 sigma of ln(density scale)
};

/// The figures of one run, by name (monteCarloFigureNames()), and what was drawn.
struct MonteCarloRun {
  long index = 0;
  std::uint64_t seed = 0;
  Eigen::Vector3d inertia_error_diag_kg_m2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d attitude_error_deg = Eigen::Vector3d::Zero();
  Eigen::Vector3d rate_error_deg_s = Eigen::Vector3d::Zero();
  double density_scale = 1.0;
  bool ok = false;
  std::string error;
  std::vector<double> figures;  ///< in the order of monteCarloFigureNames()
};

const std::vector<std::string>& monteCarloFigureNames();

/// Runs with index k in [0, n_runs) and k % shard_count == shard_index, on `threads` threads
/// (0: all cores). Sorted by index. Throws Cancelled.
std::vector<MonteCarloRun> runMonteCarlo(const Mission& mission, const GuidancePlan& plan,
                                         const MonteCarloSpread& spread, long n_runs, std::uint64_t seed,
                                         int shard_index = 0, int shard_count = 1, int threads = 0,
                                         const Progress& progress = {});

/// Percentile of sorted values, linear interpolation between order statistics (h = (n - 1) p).
double percentileOfSorted(const std::vector<double>& sorted, double p);

/// {"runs": n, "ok": m, "failed": f, "figures": {name: {"mean", "p50", "p90", "p95", "p99",
/// "max", "min"}}} over the successful runs.
std::string monteCarloPercentilesJson(const std::vector<MonteCarloRun>& runs);

}  // namespace vizir
