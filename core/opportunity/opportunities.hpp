// Imaging opportunities of a list of targets over [t0, t1]: the one computation of
// `vizir-cli opportunities` and the window's Targets dock. For each target, every window
// (window_search.hpp) with the route the plan would fly there and what its guidance predicts
// (target_route.hpp).
#pragma once

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "core/mission/mission.hpp"
#include "core/opportunity/target_route.hpp"
#include "core/opportunity/window_search.hpp"
#include "core/util/progress.hpp"

namespace vizir {

struct Opportunity {
  int target = 0;  ///< index in the targets given
  ImagingWindow window;
  std::optional<RouteSpec> route;  ///< the route the plan would fly (nullopt: it does not fit)
  RouteQuality quality;
};

struct OpportunityOptions {
  bool evaluate_routes = true;  ///< false: windows only (no guidance of the routes)
};

/// The limits of the mission: spacecraft.max_off_nadir_deg and imaging.min_sun_elevation_deg.
WindowLimits windowLimits(const Mission& mission);

/// Every target's windows in [t0, t1] (target order, then time). Throws InputError for a span
/// outside the ephemeris, Cancelled.
std::vector<Opportunity> computeOpportunities(const Mission& mission,
                                              const std::vector<TargetSpec>& targets, double t0_s,
                                              double t1_s, const OpportunityOptions& options = {},
                                              const Progress& progress = {});

/// windows.csv: target, start_s, end_s, start_utc, end_utc, min_off_nadir_deg,
/// t_min_off_nadir_s, sun_elevation_deg, law, smear_px, verdict, route_start_s, route_end_s,
/// note.
std::vector<std::string> opportunityCsvColumns();
void writeOpportunitiesCsv(std::ostream& out, const Mission& mission,
                           const std::vector<TargetSpec>& targets,
                           const std::vector<Opportunity>& opportunities);

}  // namespace vizir
