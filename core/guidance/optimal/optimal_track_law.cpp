#include "core/guidance/optimal/optimal_track_law.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/guidance/optimal/edge_optimum.hpp"
#include "core/guidance/optimal/optimal_program.hpp"
#include "core/guidance/program_angles.hpp"
#include "core/math/quaternion_kinematics.hpp"
#include "core/util/errors.hpp"

namespace vizir {
namespace {

[[noreturn]] void noSight(double t_s) {
  std::ostringstream msg;
  msg << "at t = " << t_s << " s an edge of the reference array sees past the Earth";
  throw NoSolutionError(msg.str());
}

Eigen::Vector4d startAttitude(const SpacecraftSample& s, double pitch, double roll, double yaw) {
  return toWxyz(Eigen::Quaterniond(camFromEcefAtProgram(s, pitch, roll, yaw)).normalized());
}

}  // namespace

OptimalTrackLaw::OptimalTrackLaw(const GuidanceEnvironment& env, double pitch, double roll,
                                 std::optional<double> yaw, int reference_array, double t0_s,
                                 double t1_s, double step_s, double short_route_s)
    : RateLaw(step_s), env_(env), reference_array_(reference_array) {
  const SpacecraftSample s0 = env.at(t0_s);
  t_fix_ = t0_s;
  if (yaw) {
    start_yaw_ = *yaw;
  } else {
    const auto p = optimalProgramAt(env, s0, pitch, roll, reference_array);
    if (!p) noSight(t0_s);
    start_yaw_ = p->yaw_rad;
    if (t1_s - t0_s > short_route_s) {
      // Yaw optimal at the middle: shoot on the start yaw (its effect on the yaw at the middle
      // is close to one to one, so the correction converges in a few passes).
      t_fix_ = 0.5 * (t0_s + t1_s);
      const SpacecraftSample sm = env.at(t_fix_);
      const EdgeProblem pm{&env.ellipsoid(), &env.camera(), sm.ecef.r_m, sm.ecef.v_m_s,
                           reference_array, 0.0};
      std::optional<double> target_guess;
      for (int pass = 0; pass < 8; ++pass) {
        const Eigen::Vector4d qm = integrate(t0_s, startAttitude(s0, pitch, roll, start_yaw_), t_fix_);
        const Eigen::Matrix3d R = fromWxyz(qm).toRotationMatrix();
        const ProgramAngles g = programAnglesFrom(sm.R_orbital_from_eci * sm.R_ecef_from_eci.transpose() *
                                                  R.transpose());
        if (!target_guess) {
          const auto pmid = optimalProgramAt(env, sm, g.pitch_rad, g.roll_rad, reference_array);
          if (!pmid) noSight(t_fix_);
          target_guess = pmid->yaw_rad;
        }
        auto attitude = [&](double psi) { return camFromEcefAtProgram(sm, g.pitch_rad, g.roll_rad, psi); };
        const auto opt = optimalYawNear(pm, attitude, *target_guess, 0.5);
        if (!opt) noSight(t_fix_);
        target_guess = opt->yaw_rad;
        const double err = std::remainder(opt->yaw_rad - g.yaw_rad, 2 * 3.141592653589793);
        start_yaw_ += err;
        if (std::abs(err) < 1e-9) break;
      }
    }
  }
  buildNodes(t0_s, t1_s, startAttitude(s0, pitch, roll, start_yaw_));
}

Eigen::Vector3d OptimalTrackLaw::rate(double t_s, const Eigen::Quaterniond& q) const {
  const SpacecraftSample s = env_.at(t_s);
  const EdgeProblem p{&env_.ellipsoid(), &env_.camera(), s.ecef.r_m, s.ecef.v_m_s,
                      reference_array_, 0.0};
  const auto fit = edgeOptimalRate(p, q.toRotationMatrix());
  if (!fit) noSight(t_s);
  return fit->w_cam_ecef_rad_s;
}

}  // namespace vizir
