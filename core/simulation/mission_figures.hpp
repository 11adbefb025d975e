// The figures of a whole simulation from its stretches (route_simulation.hpp):
//   - image-quality and tracking maxima (pointing, IMV, smear, attitude and rate errors) over the
//     imaging routes only: a slew images nothing, and its errors carry into the next route's
//     figures anyway;
//   - saturated_fraction over the whole simulated span, slews included, weighted by duration
//     (the share of simulated time with a saturated control period);
//   - boresight_missed_fraction over the imaging routes, weighted by duration;
//   - max_wheel_momentum_N_m_s over everything (the wheels carry momentum through the slews).
#pragma once

#include <vector>

#include "core/simulation/route_simulation.hpp"

namespace vizir {

SimFigures missionFigures(const std::vector<RouteSimulation>& stretches);

}  // namespace vizir
