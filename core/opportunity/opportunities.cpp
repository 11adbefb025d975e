#include "core/opportunity/opportunities.hpp"

#include <cmath>

#include "core/io/csv_writer.hpp"
#include "core/mission/mission_names.hpp"
#include "core/time/time_scales.hpp"
#include "core/time/utc_time.hpp"
#include "core/util/errors.hpp"

namespace vizir {

WindowLimits windowLimits(const Mission& mission) {
  WindowLimits l;
  l.max_off_nadir_deg = mission.spacecraft.max_off_nadir_deg;
  l.min_sun_elevation_deg = mission.imaging.value_or(ImagingSpec{}).min_sun_elevation_deg;
  return l;
}

std::vector<Opportunity> computeOpportunities(const Mission& mission,
                                              const std::vector<TargetSpec>& targets, double t0_s,
                                              double t1_s, const OpportunityOptions& options,
                                              const Progress& progress) {
  if (!(t1_s > t0_s)) throw InputError("the span [t0, t1] is empty");
  const GuidanceEnvironment env(mission, t0_s, t1_s);
  const WindowLimits limits = windowLimits(mission);
  std::vector<Opportunity> out;
  const double n = static_cast<double>(targets.size());
  for (size_t k = 0; k < targets.size(); ++k) {
    progress(k / n, "windows of '" + targets[k].name + "'");
    const TargetSight sight(env.ellipsoid(), targets[k]);
    for (const ImagingWindow& w : imagingWindows(env, sight, limits, t0_s, t1_s)) {
      Opportunity o;
      o.target = static_cast<int>(k);
      o.window = w;
      if (options.evaluate_routes) {
        progress((k + 0.5) / n, "guidance over '" + targets[k].name + "'");
        std::string why;
        o.route = targetRoute(mission, env, targets[k], w, why);
        if (o.route)
          o.quality = bestRouteQuality(mission, *o.route);
        else
          o.quality.note = why;
      }
      out.push_back(std::move(o));
    }
  }
  progress(1.0, "opportunities done");
  return out;
}

std::vector<std::string> opportunityCsvColumns() {
  return {"target",  "start_s",  "end_s",   "start_utc",     "end_utc",     "min_off_nadir_deg",
          "t_min_off_nadir_s", "sun_elevation_deg", "law", "smear_px", "verdict",
          "route_start_s", "route_end_s", "note"};
}

void writeOpportunitiesCsv(std::ostream& out, const Mission& mission,
                           const std::vector<TargetSpec>& targets,
                           const std::vector<Opportunity>& opportunities) {
  const MissionClock clock(*utcToJulianDate(*parseUtcIso8601(mission.epoch_utc)));
  writeCsvHeader(out, opportunityCsvColumns());
  CsvRow row;
  for (const Opportunity& o : opportunities) {
    row.clear();
    row.addText(targets.at(o.target).name)
        .add(o.window.t0_s)
        .add(o.window.t1_s)
        .add(formatUtcIso8601(clock.utc(o.window.t0_s)))
        .add(formatUtcIso8601(clock.utc(o.window.t1_s)))
        .add(o.window.min_off_nadir_deg)
        .add(o.window.t_min_off_nadir_s)
        .add(o.window.sun_elevation_deg);
    if (o.route) row.add(std::string(toString(o.quality.law)));
    else row.empty();
    if (o.quality.smear_px) row.add(*o.quality.smear_px);
    else row.empty();
    row.add(std::string(toString(o.quality.verdict)));
    if (o.quality.t1_s > o.quality.t0_s) row.add(o.quality.t0_s).add(o.quality.t1_s);
    else row.empty().empty();
    row.addText(o.quality.note);
    writeCsvRow(out, row);
  }
}

}  // namespace vizir
