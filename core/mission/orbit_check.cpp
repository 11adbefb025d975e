#include "core/mission/orbit_check.hpp"

#include <algorithm>

#include "core/mission/json_reader.hpp"
#include "core/orbit/make_ephemeris.hpp"
#include "core/time/utc_time.hpp"
#include "core/util/errors.hpp"

namespace vizir {

std::vector<std::string> orbitProblemsAtRoutes(const Mission& m, const std::string& file_label) {
  if (m.orbit.kind != OrbitKind::Tle && m.orbit.kind != OrbitKind::Ephemeris) return {};
  const auto cal = parseUtcIso8601(m.epoch_utc);
  const auto jd = cal ? utcToJulianDate(*cal) : std::nullopt;
  if (!jd) return {};  // validation reports the epoch
  const MissionClock clock(*jd);
  double t0 = 0.0, t1 = 0.0;
  for (const RouteSpec& r : m.routes) {
    t0 = std::min(t0, r.start_s);
    t1 = std::max(t1, r.start_s + r.duration_s.value_or(0.0));
  }
  const std::string where = m.orbit.kind == OrbitKind::Ephemeris ? "/orbit/file" : "/orbit";
  std::unique_ptr<Ephemeris> eph;
  try {
    eph = makeEphemeris(m.orbit, clock, t0, t1, m.ellipsoid);
  } catch (const InputError& e) {
    return {file_label + ": " + where + ": " + e.what()};
  }
  std::vector<std::string> out;
  for (size_t k = 0; k < m.routes.size(); ++k) {
    try {
      eph->stateAt(m.routes[k].start_s);
    } catch (const InputError& e) {
      out.push_back(file_label + ": " + mission_detail::childPath(mission_detail::childPath("/routes", k), "start_s") +
                    ": " + e.what());
    }
  }
  return out;
}

}  // namespace vizir
