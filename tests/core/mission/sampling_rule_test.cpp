// The closed loop's time grid is one rule: what `check` refuses, at which pointer and in which
// words, is what the closed loop refuses for the same specs built in memory.
#include <gtest/gtest.h>

#include "core/control/closed_loop.hpp"
#include "core/mission/sampling_rule.hpp"
#include "tests/core/mission/mission_test_util.hpp"

namespace vizir {
namespace {

struct Grid {
  double step_s, period_s;
  const char* pointer;  ///< "" when the grid holds
};

class SamplingGrid : public ::testing::TestWithParam<Grid> {};

TEST_P(SamplingGrid, ValidatorAndClosedLoopAgree) {
  const Grid g = GetParam();
  auto j = test::baseScenario();
  j["simulation"]["step_s"] = g.step_s;
  j["controller"]["period_s"] = g.period_s;
  const std::vector<Diagnostic> found = test::diagnosticsOf(j.dump());
  const Mission m = [&] {
    auto ok = test::baseScenario();
    Mission x = parseMission(ok.dump(), "m.json");
    x.simulation.step_s = g.step_s;
    x.controller.period_s = g.period_s;
    return x;
  }();
  auto make = [&] {
    return ClosedLoop(m.spacecraft, m.controller, m.disturbances, m.simulation,
                      [](double) { return ReferenceAttitude{}; }, [](double) { return OrbitEnvironment{}; });
  };
  if (std::string(g.pointer).empty()) {
    EXPECT_TRUE(found.empty()) << found.front().message();
    EXPECT_FALSE(samplingProblem(g.step_s, g.period_s).has_value());
    EXPECT_NO_THROW(make());
    return;
  }
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].pointer, g.pointer);
  EXPECT_EQ(found[0].code, DiagnosticCode::Rule);
  const auto problem = samplingProblem(g.step_s, g.period_s);
  ASSERT_TRUE(problem.has_value());
  EXPECT_EQ(problem->pointer, g.pointer);
  EXPECT_EQ(found[0].text, problem->text);  // the same words in the file's check ...
  try {
    make();
    ADD_FAILURE() << "the closed loop accepted step " << g.step_s << " period " << g.period_s;
  } catch (const InputError& e) {  // ... and in the closed loop's refusal
    EXPECT_EQ(std::string(e.what()), std::string(g.pointer) + ": " + problem->text);
  }
}

INSTANTIATE_TEST_SUITE_P(Grids, SamplingGrid,
                         ::testing::Values(Grid{0.01, 0.1, ""}, Grid{0.025, 0.1, ""}, Grid{0.1, 0.1, ""},
                                           Grid{0.2, 0.1, "/simulation/step_s"},
                                           Grid{0.03, 0.1, "/controller/period_s"},
                                           Grid{0.3, 0.5, "/controller/period_s"}),
                         [](const ::testing::TestParamInfo<Grid>& i) {  // "step_0_03_period_0_1"
                           std::string n = "step_" + std::to_string(i.param.step_s) + "_period_" +
                                           std::to_string(i.param.period_s);
                           for (char& c : n) c = c == '.' ? '_' : c;
                           return n;
                         });

TEST(SamplingRule, NonPositiveAndNotFiniteAreTheChecksOwn) {
  EXPECT_EQ(samplingProblem(-0.01, 0.1)->code, DiagnosticCode::NotPositive);
  EXPECT_EQ(samplingProblem(0.01, 0.0)->pointer, "/controller/period_s");
  EXPECT_EQ(samplingProblem(std::nan(""), 0.1)->code, DiagnosticCode::NotFinite);
  EXPECT_EQ(stepsPerPeriod(0.025, 0.1), 4);
  EXPECT_FALSE(controllerKindProblem("pd_lyapunov").has_value());
  EXPECT_TRUE(controllerKindProblem("pid").has_value());
}

}  // namespace
}  // namespace vizir
