#include <gtest/gtest.h>

#include <sstream>

#include "core/mission/mission_json.hpp"
#include "core/simulation/monte_carlo.hpp"
#include "core/simulation/monte_carlo_csv.hpp"

namespace vizir {
namespace {

struct Study {
  Mission mission = loadMission(std::string(VIZIR_SOURCE_DIR) + "/resources/missions/demo.json");
  std::shared_ptr<const GuidancePlan> plan = GuidancePlan::compute(mission, GuidanceOptions::routeOnly(1));
};

const Study& study() {
  static const Study s;
  return s;
}

TEST(MonteCarlo, PercentilesInterpolateOrderStatistics) {
  const std::vector<double> x{1.0, 2.0, 4.0, 8.0, 16.0};
  EXPECT_EQ(percentileOfSorted(x, 0.0), 1.0);
  EXPECT_EQ(percentileOfSorted(x, 0.5), 4.0);
  EXPECT_EQ(percentileOfSorted(x, 1.0), 16.0);
  EXPECT_DOUBLE_EQ(percentileOfSorted(x, 0.9), 8.0 + 0.6 * 8.0);
}

TEST(MonteCarlo, ShardsMergeIntoTheSinglePieceStudyExactly) {
  const Study& s = study();
  const MonteCarloSpread spread;
  MonteCarloStudy whole{5, 42, runMonteCarlo(s.mission, *s.plan, spread, 5, 42, 0, 1, 2)};
  std::vector<MonteCarloStudy> shards;
  for (int i = 0; i < 2; ++i) {
    MonteCarloStudy part{5, 42, runMonteCarlo(s.mission, *s.plan, spread, 5, 42, i, 2, 1)};
    std::stringstream file;  // through the CSV, as mc-merge does
    writeMonteCarloCsv(file, part);
    shards.push_back(readMonteCarloCsv(file, "shard"));
  }
  const MonteCarloStudy merged = mergeMonteCarloStudies({shards[1], shards[0]});
  ASSERT_EQ(merged.runs.size(), 5u);
  EXPECT_EQ(monteCarloPercentilesJson(merged.runs), monteCarloPercentilesJson(whole.runs));
  for (size_t k = 0; k < 5; ++k) {
    EXPECT_TRUE(whole.runs[k].ok) << whole.runs[k].error;
    EXPECT_EQ(merged.runs[k].figures, whole.runs[k].figures);
    EXPECT_EQ(merged.runs[k].seed, 42u + k);
  }
  // The draws differ between runs and act on the figures.
  EXPECT_NE(whole.runs[0].attitude_error_deg, whole.runs[1].attitude_error_deg);
  EXPECT_NE(whole.runs[0].figures[4], whole.runs[1].figures[4]);
  EXPECT_THROW(mergeMonteCarloStudies({shards[0], shards[0]}), InputError);
}

TEST(MonteCarlo, RejectsAForeignFileAndABadShard) {
  std::stringstream bad("t_s,route\n1,2\n");
  EXPECT_THROW(readMonteCarloCsv(bad, "x.csv"), InputError);
  EXPECT_THROW(runMonteCarlo(study().mission, *study().plan, {}, 4, 1, 2, 2), InputError);
}

}  // namespace
}  // namespace vizir
