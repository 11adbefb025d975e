// Per-run figures of a Monte Carlo study as CSV (one row per run, %.17g so that a merge of
// shards reproduces the single-run percentiles exactly). Columns: study_runs, base_seed, run,
// seed, dJ_{xx,yy,zz}_kg_m2, attitude_error_{x,y,z}_deg, rate_error_{x,y,z}_deg_s,
// density_scale, ok, then monteCarloFigureNames(), then error (the message of a failed run,
// commas replaced by semicolons).
#pragma once

#include <cstdint>
#include <istream>
#include <ostream>
#include <string>
#include <vector>

#include "core/simulation/monte_carlo.hpp"

namespace vizir {

struct MonteCarloStudy {
  long n_runs = 0;
  std::uint64_t base_seed = 0;
  std::vector<MonteCarloRun> runs;
};

void writeMonteCarloCsv(std::ostream& out, const MonteCarloStudy& study);

/// Throws InputError naming `what` (the file) and the line on a malformed file.
MonteCarloStudy readMonteCarloCsv(std::istream& in, const std::string& what);

/// Union of shards of one study, sorted by run. Throws InputError when the shards belong to
/// different studies (runs or base seed differ) or repeat a run.
MonteCarloStudy mergeMonteCarloStudies(const std::vector<MonteCarloStudy>& shards);

}  // namespace vizir
