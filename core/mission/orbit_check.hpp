// What `vizir-cli check` adds for the orbits read from elsewhere, beyond the scenario's own rules
// (core/mission/mission_validate.cpp, which only sees that a TLE reads and a file exists): the
// ephemeris file reads (the readers' FILE:LINE messages), and the orbit exists at every route's
// start (a file whose span covers it, a TLE that SGP4 can still propagate then).
#pragma once

#include <string>
#include <vector>

#include "core/mission/mission.hpp"

namespace vizir {

/// "FILE_LABEL: /pointer: problem" lines; empty for the analytic orbit kinds and when all is well.
/// `m` must have passed validation (its epoch reads).
std::vector<std::string> orbitProblemsAtRoutes(const Mission& m, const std::string& file_label);

}  // namespace vizir
