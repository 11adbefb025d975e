// A reviewer's figures of each route of a computed mission (the report's table): kind, law,
// span, off-nadir range, the worst smear the guidance predicts and the closed loop's, the
// simulated errors beside the 000 §3.3 bounds, and one verdict (core/imaging/image_quality,
// judged on the simulated attitude when there is one: what the image will be).
#pragma once

#include <string>
#include <vector>

#include "core/mission/mission.hpp"
#include "core/planning/mission_plan.hpp"

namespace vizir {

struct RouteFigures {
  int route_index = 0;
  std::string name, kind, law;
  bool computed = false;
  std::string error;                  ///< why it has no answer ("/routes/N ...")
  std::vector<std::string> warnings;
  double start_s = 0.0, duration_s = 0.0;
  double off_nadir_min_deg = 0.0, off_nadir_max_deg = 0.0;
  double guidance_smear_px = 0.0;     ///< worst over its imaging stretches (NaN: a sight missed)
  bool simulated = false;
  double sim_smear_px = 0.0;
  double max_attitude_error_arcsec = 0.0, bound_attitude_error_arcsec = 0.0;
  double max_rate_error_deg_s = 0.0, bound_rate_error_deg_s = 0.0;
  double max_pointing_error_m = 0.0, saturated_fraction = 0.0;
  std::string verdict;  ///< pass, marginal, fail, or "no answer"
};

/// One per route of the file (its order); the guidance sampled every step_s.
std::vector<RouteFigures> routeFigures(const Mission& mission, const MissionPlan& computed, double step_s = 1.0);

}  // namespace vizir
