// The residual-IMV map of seed 002 figs 5.1-5.10 (vizir-cli imv-map): over a grid of boresight
// pitch alpha and roll beta (+-G deg, step S) at one instant, the residual IMV at the reference
// array's edges under a law, and the optimal yaws at every point.
//  - law alignment (002 §4.3, figs 5.1-5.2): yaw of the exact eq 3.22, rate of eq 4.5 solved
//    exactly (alignment_law.hpp);
//  - law optimal (002 §5, figs 5.7-5.10): the exact optimum, yaw and rate (optimal_program.hpp).
// Rows are computed by std::thread workers, one grid row (fixed pitch) at a time.
#pragma once

#include <string>
#include <vector>

#include "core/guidance/guidance_environment.hpp"
#include "core/guidance/optimal/seed_optimum.hpp"
#include "core/imaging/image_motion.hpp"
#include "core/io/csv_writer.hpp"
#include "core/util/progress.hpp"

namespace vizir {

enum class MapLaw { Alignment, Optimal };

struct ImvMapOptions {
  MapLaw law = MapLaw::Optimal;
  double grid_deg = 70.0;
  double step_deg = 1.0;
  int reference_array = 0;
  double t_s = 0.0;
  int threads = 0;  ///< 0: std::thread::hardware_concurrency()
};

struct ImvMapRow {
  double pitch_deg = 0.0, roll_deg = 0.0;
  bool valid = false;                 ///< false where a sight misses the Earth
  double yaw_deg = 0.0;               ///< the law's yaw (program psi)
  ImageVelocity res_left, res_right;  ///< (Vx - V*, Vz) at z - lambda, z + lambda, m/s
  SeedYawRoots analytic;              ///< rad
  bool have_analytic = false;
  double yaw_exact_deg = 0.0;         ///< exact optimum of eq 5.1
  int zone = 0;                       ///< fig 5.6
  int root = 0;                       ///< analytic root the exact optimum came from
};

/// Row-major over pitch then roll. Throws InputError on a bad grid or array.
std::vector<ImvMapRow> computeImvMap(const GuidanceEnvironment& env, const ImvMapOptions& options,
                                     const Progress& progress = {});

const std::vector<std::string>& imvMapColumns();
CsvRow imvMapCsvRow(const ImvMapRow& row);

}  // namespace vizir
