// Seed 002 §5 at one boresight: the analytic roots (seed_optimum.hpp) as first guesses, the
// exact optimum (edge_optimum.hpp) refined from each, and the choice among them.
//
// Choice (§5.3, fig 5.6, made robust): every analytic root that exists (psi_opt0, psi_opt1,2) is
// refined to the nearest local minimum of the exact J; the root of fig 5.6's zone is taken if
// its refined residual is within 1 um/s (rms over the edges) of the best, else the best. A
// route fixes its yaw once and then follows it continuously (optimal_track_law.hpp,
// optimal_path_law.hpp), so the zone boundaries never cause a jump inside a route.
#pragma once

#include <optional>

#include "core/guidance/guidance_environment.hpp"
#include "core/guidance/optimal/edge_optimum.hpp"
#include "core/guidance/optimal/seed_optimum.hpp"

namespace vizir {

/// R_cam_from_ecef for program angles relative to the orbital frame at s (002 eq 3.2).
Eigen::Matrix3d camFromEcefAtProgram(const SpacecraftSample& s, double alpha_rad, double beta_rad,
                                     double psi_rad);

/// The seed's geometry at (alpha, beta) for array k; nullopt if the boresight misses the Earth.
std::optional<SeedScanGeometry> seedGeometryAt(const GuidanceEnvironment& env,
                                               const SpacecraftSample& s, double alpha_rad,
                                               double beta_rad, int array);

struct OptimalProgramPoint {
  SeedScanGeometry geometry;
  SeedYawRoots analytic;
  int zone = 0;            ///< fig 5.6
  int root = 0;            ///< the analytic root the chosen exact optimum was refined from
  double yaw_rad = 0.0;    ///< exact optimal yaw (program psi)
  EdgeFit fit;             ///< its optimal rate and residuals
};

/// Nullopt when the boresight or an edge's sight misses the Earth.
std::optional<OptimalProgramPoint> optimalProgramAt(const GuidanceEnvironment& env,
                                                    const SpacecraftSample& s, double alpha_rad,
                                                    double beta_rad, int array);

}  // namespace vizir
