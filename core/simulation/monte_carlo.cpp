#include "core/simulation/monte_carlo.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>
#include <thread>

#include <nlohmann/json.hpp>

#include "core/earth/constants.hpp"
#include "core/simulation/mission_figures.hpp"
#include "core/simulation/route_simulation.hpp"
#include "core/util/errors.hpp"

namespace vizir {
namespace {

// splitmix64 (Steele, Lea, Flood 2014): a full-period 64-bit generator, portable.
class Normal {
 public:
  explicit Normal(std::uint64_t seed) : state_(seed) {}
  double operator()() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double u1 = uniformOpen(), u2 = uniformOpen();
    const double r = std::sqrt(-2.0 * std::log(u1));
    spare_ = r * std::sin(2.0 * kPi * u2);
    has_spare_ = true;
    return r * std::cos(2.0 * kPi * u2);
  }

 private:
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  double uniformOpen() { return (static_cast<double>(next() >> 11) + 0.5) * 0x1.0p-53; }  // (0, 1)
  std::uint64_t state_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

MonteCarloRun oneRun(const Mission& base, const GuidancePlan& plan, const MonteCarloSpread& spread, long k,
                     std::uint64_t seed, const Progress& progress) {
  MonteCarloRun run;
  run.index = k;
  run.seed = seed + static_cast<std::uint64_t>(k);
  Normal normal(run.seed);
  Mission m = base;
  for (int i = 0; i < 3; ++i) {
    run.inertia_error_diag_kg_m2(i) = m.spacecraft.inertia_kg_m2[i][i] * spread.inertia_error_fraction * normal();
    m.disturbances.inertia_error_kg_m2[i][i] += run.inertia_error_diag_kg_m2(i);
  }
  for (int i = 0; i < 3; ++i) run.attitude_error_deg(i) = m.simulation.initial_attitude_error_deg[i] + spread.attitude_error_deg * normal();
  for (int i = 0; i < 3; ++i) run.rate_error_deg_s(i) = m.simulation.initial_rate_error_deg_s[i] + spread.rate_error_deg_s * normal();
  run.density_scale = std::exp(spread.density_log_sigma * normal());
  SimulationOptions o;
  o.keep_rows = false;
  o.initial_attitude_error_deg = run.attitude_error_deg;
  o.initial_rate_error_deg_s = run.rate_error_deg_s;
  o.atmosphere_density_scale = run.density_scale;
  run.figures.assign(monteCarloFigureNames().size(), 0.0);
  try {
    const SimFigures f = missionFigures(simulatePlan(m, plan, o, Progress{{}, progress.cancel}));
    const double v[] = {f.max_pointing_error_m, f.max_imv_long_error_m_s * 1e3, f.max_imv_trans_error_m_s * 1e3,
                        f.max_smear_px, f.max_attitude_error_rad * kRadToDeg * 3600.0,
                        f.max_rate_error_rad_s * kRadToDeg, f.saturated_fraction};
    for (size_t i = 0; i < run.figures.size(); ++i) run.figures[i] = v[i];
    run.ok = true;
  } catch (const Cancelled&) {
    throw;
  } catch (const InputError& e) {
    run.error = e.what();
  }
  return run;
}

}  // namespace

const std::vector<std::string>& monteCarloFigureNames() {
  static const std::vector<std::string> names{
      "max_pointing_error_m", "max_imv_long_error_mm_s", "max_imv_trans_error_mm_s", "max_smear_px",
      "max_attitude_error_arcsec", "max_rate_error_deg_s", "saturated_fraction"};
  return names;
}

std::vector<MonteCarloRun> runMonteCarlo(const Mission& mission, const GuidancePlan& plan,
                                         const MonteCarloSpread& spread, long n_runs, std::uint64_t seed,
                                         int shard_index, int shard_count, int threads,
                                         const Progress& progress) {
  if (n_runs < 1) throw InputError("--monte-carlo: the number of runs must be at least 1");
  if (shard_count < 1 || shard_index < 0 || shard_index >= shard_count)
    throw InputError("--shard i/n: need 0 <= i < n");
  std::vector<long> mine;
  for (long k = shard_index; k < n_runs; k += shard_count) mine.push_back(k);
  std::vector<MonteCarloRun> runs(mine.size());
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  threads = static_cast<int>(std::min<size_t>(threads, std::max<size_t>(1, mine.size())));
  std::atomic<size_t> next{0};
  std::atomic<size_t> done{0};
  std::atomic<bool> cancelled{false};
  std::mutex report_mutex;
  auto worker = [&] {
    try {
      for (size_t i = next++; i < mine.size(); i = next++) {
        if (cancelled) return;
        runs[i] = oneRun(mission, plan, spread, mine[i], seed, progress);
        const size_t d = ++done;
        std::lock_guard<std::mutex> lock(report_mutex);
        if (progress.report) progress.report(double(d) / double(mine.size()), "Monte Carlo runs");
      }
    } catch (const Cancelled&) {
      cancelled = true;
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  if (cancelled) throw Cancelled();
  return runs;
}

double percentileOfSorted(const std::vector<double>& x, double p) {
  if (x.empty()) return std::nan("");
  const double h = (static_cast<double>(x.size()) - 1.0) * p;
  const size_t lo = static_cast<size_t>(std::floor(h));
  const size_t hi = std::min(lo + 1, x.size() - 1);
  return x[lo] + (h - static_cast<double>(lo)) * (x[hi] - x[lo]);
}

std::string monteCarloPercentilesJson(const std::vector<MonteCarloRun>& runs) {
  nlohmann::json j;
  long ok = 0;
  for (const MonteCarloRun& r : runs) ok += r.ok ? 1 : 0;
  j["runs"] = runs.size();
  j["ok"] = ok;
  j["failed"] = static_cast<long>(runs.size()) - ok;
  nlohmann::json figures = nlohmann::json::object();
  const auto& names = monteCarloFigureNames();
  for (size_t i = 0; i < names.size(); ++i) {
    std::vector<double> v;
    for (const MonteCarloRun& r : runs)
      if (r.ok) v.push_back(r.figures[i]);
    std::sort(v.begin(), v.end());
    nlohmann::json f;
    if (!v.empty()) {
      double sum = 0.0;
      for (double x : v) sum += x;  // sorted order: the same sum for any sharding
      f["mean"] = sum / static_cast<double>(v.size());
      f["min"] = v.front();
      f["p50"] = percentileOfSorted(v, 0.50);
      f["p90"] = percentileOfSorted(v, 0.90);
      f["p95"] = percentileOfSorted(v, 0.95);
      f["p99"] = percentileOfSorted(v, 0.99);
      f["max"] = v.back();
    }
    figures[names[i]] = f;
  }
  j["figures"] = figures;
  return j.dump(2) + "\n";
}

}  // namespace vizir
