// vizir-cli mc-merge SHARD.csv... --out merged.csv [--summary percentiles.json]
#include <fstream>
#include <iostream>

#include "app/cli/command.hpp"
#include "core/io/run_files.hpp"
#include "core/simulation/monte_carlo_csv.hpp"
#include "core/util/errors.hpp"

namespace vizir::cli {
namespace {

int runMerge(const std::vector<std::string>& argv) {
  const Args args(argv, {"out", "summary"}, {});
  if (args.positional().empty())
    throw InputError("usage: vizir-cli mc-merge SHARD.csv... --out merged.csv (see --help)");
  RunFiles files;
  for (const std::string& path : args.positional()) files.input(path);
  const std::string out_path = args.require("out");
  files.output("out", out_path);
  if (const auto summary = args.value("summary")) files.output("summary", *summary);
  std::vector<MonteCarloStudy> shards;
  for (const std::string& path : args.positional()) {
    std::ifstream in(path);
    if (!in) throw InputError(path + ": cannot read the file");
    shards.push_back(readMonteCarloCsv(in, path));
  }
  const MonteCarloStudy merged = mergeMonteCarloStudies(shards);
  if (static_cast<long>(merged.runs.size()) != merged.n_runs)
    std::cerr << "mc-merge: warning: " << merged.runs.size() << " of the study's " << merged.n_runs
              << " runs present\n";
  writeMonteCarloCsv(files.stream(out_path), merged);
  const std::string percentiles = monteCarloPercentilesJson(merged.runs);
  if (const auto summary = args.value("summary")) files.write(*summary, percentiles);
  files.commit();
  if (!args.has("summary")) std::cout << percentiles;
  return 0;
}

const CommandRegistration kMerge{Command{
    "mc-merge", "joins Monte Carlo shards (simulate --monte-carlo --shard) and their percentiles",
    "usage: vizir-cli mc-merge SHARD.csv... --out merged.csv [--summary percentiles.json]\n\n"
    "Reads the per-run files of `vizir-cli simulate --monte-carlo N --seed S --shard i/n`, checks\n"
    "that they come from one study (same N and S) without a repeated run, and writes the runs\n"
    "sorted by index and the percentiles, identical to those of the study run in one piece.\n"
    "Percentiles go to --summary, or to stdout when it is absent.\n",
    runMerge}};

}  // namespace
}  // namespace vizir::cli
