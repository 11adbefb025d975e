#include "core/orbit/orbit_spec.hpp"

#include <filesystem>

namespace vizir {

std::string ephemerisPath(const OrbitSpec& o) {
  namespace fs = std::filesystem;
  const fs::path f(o.ephemeris_file);
  if (f.is_absolute() || o.base_dir.empty() || o.ephemeris_file.empty()) return o.ephemeris_file;
  return (fs::path(o.base_dir) / f).string();
}

}  // namespace vizir
