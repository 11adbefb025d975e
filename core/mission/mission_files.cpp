// Files a scenario names (the ephemeris of an "ephemeris" orbit): where they are read from, and
// how their relative names follow the scenario when it is saved elsewhere.
#include <filesystem>

#include "core/mission/mission.hpp"
#include "core/mission/mission_detail.hpp"

namespace vizir {

namespace fs = std::filesystem;

namespace mission_detail {

std::string folderOf(const std::string& scenario_path) {
  const fs::path p = fs::path(scenario_path).parent_path();
  return p.empty() ? std::string(".") : p.string();
}

OrbitSpec rebasedOrbit(const OrbitSpec& o, const std::string& folder) {
  OrbitSpec out = o;
  out.base_dir = folder;
  if (o.kind != OrbitKind::Ephemeris || o.ephemeris_file.empty() || fs::path(o.ephemeris_file).is_absolute())
    return out;
  std::error_code ec;
  const fs::path from = fs::absolute(fs::path(ephemerisPath(o)), ec).lexically_normal();
  const fs::path to = fs::absolute(fs::path(folder), ec).lexically_normal();
  if (ec) return out;
  const fs::path rel = from.lexically_relative(to);
  out.ephemeris_file = rel.empty() ? from.string() : rel.string();
  return out;
}

}  // namespace mission_detail
}  // namespace vizir
