#include "core/guidance/optimal/optimal_program.hpp"

#include <cmath>

#include "core/earth/constants.hpp"
#include "core/earth/ray_ellipsoid.hpp"
#include "core/guidance/program_angles.hpp"

namespace vizir {

Eigen::Matrix3d camFromEcefAtProgram(const SpacecraftSample& s, double alpha, double beta,
                                     double psi) {
  const Eigen::Matrix3d R_ecef_from_orb = s.R_ecef_from_eci * s.R_orbital_from_eci.transpose();
  return (R_ecef_from_orb * R_orbital_from_cam({alpha, beta, psi})).transpose();
}

std::optional<SeedScanGeometry> seedGeometryAt(const GuidanceEnvironment& env,
                                               const SpacecraftSample& s, double alpha,
                                               double beta, int array) {
  const Eigen::Vector3d bore = camFromEcefAtProgram(s, alpha, beta, 0.0).row(2).transpose();
  const RayIntersection hit = intersectRay(env.ellipsoid(), s.ecef.r_m, bore);
  if (hit.hit != RayHit::Hit) return std::nullopt;
  const Camera& cam = env.camera();
  const DetectorArray& arr = cam.arrays.at(array);
  SeedScanGeometry g;
  g.alpha_rad = alpha;
  g.beta_rad = beta;
  g.W_orb_m_s = s.R_orbital_from_eci * s.R_ecef_from_eci.transpose() * s.ecef.v_m_s;
  g.r_m = s.ecef.r_m.norm();
  g.R3_m = hit.point_ecef_m.norm();
  g.x_f = arr.centre.x_m / cam.focal_length_m;
  g.z_f = arr.centre.z_m / cam.focal_length_m;
  g.lambda_f = arr.half_length_m / cam.focal_length_m;
  return g;
}

std::optional<OptimalProgramPoint> optimalProgramAt(const GuidanceEnvironment& env,
                                                    const SpacecraftSample& s, double alpha,
                                                    double beta, int array) {
  const auto g = seedGeometryAt(env, s, alpha, beta, array);
  if (!g) return std::nullopt;
  OptimalProgramPoint out;
  out.geometry = *g;
  out.analytic = seedOptimalYaw(*g);
  out.zone = seedRootZone(alpha * kRadToDeg, beta * kRadToDeg);
  const EdgeProblem p{&env.ellipsoid(), &env.camera(), s.ecef.r_m, s.ecef.v_m_s, array, 0.0};
  auto attitude = [&](double psi) { return camFromEcefAtProgram(s, alpha, beta, psi); };
  std::optional<YawOptimum> refined[3];
  const std::optional<double> guesses[3] = {out.analytic.opt0, out.analytic.opt1, out.analytic.opt2};
  int best = -1;
  for (int k = 0; k < 3; ++k) {
    if (!guesses[k]) continue;
    refined[k] = optimalYawNear(p, attitude, *guesses[k], 0.5);
    if (refined[k] && (best < 0 || refined[k]->fit.J < refined[best]->fit.J)) best = k;
  }
  if (best < 0) return std::nullopt;
  int chosen = best;
  const int z = out.zone;
  if (refined[z] && std::sqrt(refined[z]->fit.J / 4) <= std::sqrt(refined[best]->fit.J / 4) + 1e-6)
    chosen = z;
  out.yaw_rad = refined[chosen]->yaw_rad;
  // Report the analytic root nearest to the optimum found (a descent may cross into the basin
  // of another root).
  double nearest = 1e300;
  for (int k = 0; k < 3; ++k)
    if (guesses[k] && std::abs(*guesses[k] - out.yaw_rad) < nearest)
      nearest = std::abs(*guesses[k] - out.yaw_rad), out.root = k;
  out.fit = refined[chosen]->fit;
  return out;
}

}  // namespace vizir
