// Quaternion sign flips are counted as the file has them (a regression: "84247 flips" reported for
// a day whose file has 2 adjacent pairs with q.q' < 0): pairs of neighbouring samples as
// written, while the kept series is made continuous.
#include <gtest/gtest.h>

#include "core/telemetry/telemetry_clean.hpp"

namespace vizir {
namespace {

TEST(SignFlips, CountedAsAdjacentPairsOfTheFileAndMadeContinuous) {
  Telemetry tm;
  // Signs + + - - - - + : two pairs with q.q' < 0 (samples 1-2 and 5-6).
  const int sign[] = {1, 1, -1, -1, -1, -1, 1};
  for (int k = 0; k < 7; ++k) {
    TelemetrySample s;
    s.t_s = k;
    s.line = k + 2;
    s.has_attitude = true;
    s.q_body_from_eci = Eigen::Quaterniond(Eigen::AngleAxisd(0.01 * k, Eigen::Vector3d::UnitZ()));
    s.q_body_from_eci.coeffs() *= sign[k];
    tm.samples.push_back(s);
  }
  std::vector<ReplayEvent> events;
  const AttitudeSeries out = cleanAttitudes(tm, events);
  ASSERT_EQ(out.q_body_from_eci.size(), 7u);
  for (size_t k = 1; k < 7; ++k) EXPECT_GT(out.q_body_from_eci[k].coeffs().dot(out.q_body_from_eci[k - 1].coeffs()), 0.0);
  size_t reports = 0;
  for (const ReplayEvent& e : events)
    if (e.kind == ReplayEventKind::SignFlips) {
      ++reports;
      EXPECT_EQ(e.count, 2u) << e.message;
    }
  EXPECT_EQ(reports, 1u);
  // A file whose samples are all of one sign has none.
  for (TelemetrySample& s : tm.samples) s.q_body_from_eci.coeffs() = s.q_body_from_eci.coeffs().cwiseAbs();
  events.clear();
  cleanAttitudes(tm, events);
  for (const ReplayEvent& e : events) EXPECT_NE(e.kind, ReplayEventKind::SignFlips) << e.message;
}

}  // namespace
}  // namespace vizir
