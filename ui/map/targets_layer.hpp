// The map's Targets layer: each target of the mission where it lies, coloured by its verdict
// (ui/targets/target_verdicts.hpp: ok, smear, too curved, not planned, not computed yet), with
// its name: a point as a disc, an area as its polygon filled translucent (and a diamond at its
// first vertex while the polygon is too small to see). Draws only what it is given.
#pragma once

#include <vector>

#include "core/mission/mission.hpp"
#include "ui/targets/target_verdicts.hpp"

class QPainter;

namespace vizir::ui {

class MapView;

/// `status[k]` for targets[k] (missing ones: not computed).
void drawTargets(QPainter& p, const MapView& v, const std::vector<TargetSpec>& targets,
                 const std::vector<TargetStatus>& status);

}  // namespace vizir::ui
