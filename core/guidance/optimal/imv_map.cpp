#include "core/guidance/optimal/imv_map.hpp"

#include <atomic>
#include <cmath>
#include <mutex>
#include <thread>

#include "core/earth/constants.hpp"
#include "core/guidance/alignment_law.hpp"
#include "core/guidance/optimal/optimal_program.hpp"
#include "core/util/errors.hpp"

namespace vizir {
namespace {

ImvMapRow mapPoint(const GuidanceEnvironment& env, const SpacecraftSample& s,
                   const ImvMapOptions& o, double pitch_deg, double roll_deg) {
  ImvMapRow row;
  row.pitch_deg = pitch_deg;
  row.roll_deg = roll_deg;
  const double a = pitch_deg * kDegToRad, b = roll_deg * kDegToRad;
  const auto opt = optimalProgramAt(env, s, a, b, o.reference_array);
  if (!opt) return row;
  row.analytic = opt->analytic;
  row.have_analytic = true;
  row.yaw_exact_deg = opt->yaw_rad * kRadToDeg;
  row.zone = opt->zone;
  row.root = opt->root;
  if (o.law == MapLaw::Optimal) {
    row.yaw_deg = row.yaw_exact_deg;
    row.res_left = opt->fit.res_left;
    row.res_right = opt->fit.res_right;
    row.valid = true;
    return row;
  }
  try {
    const Eigen::Matrix3d R = trackStartAttitude(env, s, a, b, std::nullopt).toRotationMatrix();
    const Eigen::Vector3d w = alignmentRate(env, s, R, o.reference_array);
    const EdgeProblem p{&env.ellipsoid(), &env.camera(), s.ecef.r_m, s.ecef.v_m_s,
                        o.reference_array, 0.0};
    const auto fit = edgeResiduals(p, R, w);
    if (!fit) return row;
    row.yaw_deg = programAnglesFrom(s.R_orbital_from_eci * s.R_ecef_from_eci.transpose() *
                                    R.transpose()).yaw_rad * kRadToDeg;
    row.res_left = fit->res_left;
    row.res_right = fit->res_right;
    row.valid = true;
  } catch (const NoSolutionError&) {
  }
  return row;
}

}  // namespace

std::vector<ImvMapRow> computeImvMap(const GuidanceEnvironment& env, const ImvMapOptions& o,
                                     const Progress& progress) {
  if (!(o.grid_deg > 0.0 && o.grid_deg <= 89.0))
    throw InputError("--grid-deg " + std::to_string(o.grid_deg) + ": must be in (0, 89]");
  if (!(o.step_deg > 0.0 && o.step_deg <= o.grid_deg))
    throw InputError("--step-deg " + std::to_string(o.step_deg) + ": must be in (0, grid]");
  if (o.reference_array < 0 || o.reference_array >= static_cast<int>(env.camera().arrays.size()))
    throw InputError("--array " + std::to_string(o.reference_array) + ": the camera has " +
                     std::to_string(env.camera().arrays.size()) + " arrays");
  const int n = static_cast<int>(std::floor(2.0 * o.grid_deg / o.step_deg + 1e-9)) + 1;
  const SpacecraftSample s = env.at(o.t_s);
  std::vector<ImvMapRow> rows(static_cast<size_t>(n) * n);
  std::atomic<int> next{0}, done{0};
  std::atomic<bool> stop{false};
  std::mutex report_mutex;
  std::exception_ptr failure;
  auto work = [&](bool reporter) {
    try {
      for (int i = next++; i < n && !stop; i = next++) {
        const double pitch = -o.grid_deg + i * o.step_deg;
        for (int j = 0; j < n; ++j)
          rows[static_cast<size_t>(i) * n + j] = mapPoint(env, s, o, pitch, -o.grid_deg + j * o.step_deg);
        const int d = ++done;
        if (reporter) progress(double(d) / n, "imv map");
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(report_mutex);
      if (!failure) failure = std::current_exception();
      stop = true;
    }
  };
  const int threads = std::max(1, o.threads > 0 ? o.threads
                                                : static_cast<int>(std::thread::hardware_concurrency()));
  std::vector<std::thread> pool;
  for (int k = 1; k < threads; ++k) pool.emplace_back(work, false);
  work(true);
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  return rows;
}

const std::vector<std::string>& imvMapColumns() {
  static const std::vector<std::string> cols{
      "pitch_deg", "roll_deg", "valid", "yaw_deg",
      "long_left_mm_s", "long_right_mm_s", "trans_left_mm_s", "trans_right_mm_s",
      "psi_bar0_deg", "psi_bar1_deg", "psi_bar2_deg",
      "psi_opt0_deg", "psi_opt1_deg", "psi_opt2_deg", "psi_exact_deg", "zone", "root"};
  return cols;
}

CsvRow imvMapCsvRow(const ImvMapRow& r) {
  CsvRow row;
  row.add(r.pitch_deg).add(r.roll_deg).add(r.valid ? 1 : 0);
  if (r.valid) {
    row.add(r.yaw_deg).add(r.res_left.vx_m_s * 1e3).add(r.res_right.vx_m_s * 1e3)
        .add(r.res_left.vz_m_s * 1e3).add(r.res_right.vz_m_s * 1e3);
  } else {
    for (int k = 0; k < 5; ++k) row.empty();
  }
  const double nan = std::nan("");
  if (r.have_analytic) {
    const SeedYawRoots& a = r.analytic;
    row.add(a.bar0 * kRadToDeg).add(a.bar1.value_or(nan) * kRadToDeg).add(a.bar2.value_or(nan) * kRadToDeg)
        .add(a.opt0 * kRadToDeg).add(a.opt1.value_or(nan) * kRadToDeg).add(a.opt2.value_or(nan) * kRadToDeg)
        .add(r.yaw_exact_deg).add(r.zone).add(r.root);
  } else {
    for (int k = 0; k < 9; ++k) row.empty();
  }
  return row;
}

}  // namespace vizir
