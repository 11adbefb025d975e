// Telemetry replay at ground-station scale (README), all in one run so that the ratios
// between the figures hold (the machine is shared: compare CPU times):
//   BM_ReplayOneDayAt1Hz: the core alone, one day of 1 Hz telemetry (86,400 samples, 5 m /
//     10 arcsec noise) in memory: build the replay (cleaning, sliding least-squares smoothing,
//     orbit-aware blend, MRP spline) and sample it at every second. The budget: 0.5 s.
//   BM_ReplayCli/DAYS: `vizir-cli replay TM.csv --scenario demo.json --out r.csv` through the
//     command's own code path (core/replay/replay_run.hpp) on a generated telemetry CSV of 1
//     or 10 days at 1 Hz (with time_utc; the scenario's epoch puts the Sun and Moon columns in).
//     The goals: 1 day <= 0.5 s, 10 days <= 5 s, time linear in the data. Its counters give it
//     beside the core figure measured in the same process (the core's work on as many days, run
//     beforehand): cpu_x_core and wall_x_core, the CLI's process CPU and wall time over the
//     core's.
//   BM_ReplayStage/STAGE: the CLI's stages on the one-day file, each alone: 0 reading the CSV,
//     1 building the replay, 2 sampling it at every output time, 3 writing the rows (text only).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <map>

#include "core/earth/constants.hpp"
#include "core/frames/orbital_frame.hpp"
#include "core/io/csv_writer.hpp"
#include "core/mission/mission_json.hpp"
#include "core/orbit/kepler_ephemeris.hpp"
#include "core/orbit/keplerian_elements.hpp"
#include "core/telemetry/replay.hpp"
#include "core/telemetry/replay_csv.hpp"
#include "core/replay/replay_run.hpp"
#include "core/telemetry/synthesizer.hpp"
#include "core/telemetry/telemetry_csv.hpp"
#include "core/telemetry/telemetry_file.hpp"

namespace {

using namespace vizir;

const Mission& demo() {
  static const Mission m = loadMission(std::string(VIZIR_SOURCE_DIR) + "/resources/missions/demo.json");
  return m;
}

JulianDate2 demoEpoch() { return *utcToJulianDate(*parseUtcIso8601(demo().epoch_utc)); }

/// `days` of 1 Hz telemetry along an SSO-like orbit, the body on the orbital frame, noisy.
Telemetry daysOfTelemetry(int days, std::optional<JulianDate2> epoch) {
  const KeplerEphemeris orbit(
      stateFromElements(KeplerianElements{6978137.0, 0.001, 97.8 * kDegToRad, 1.0, 0.5, 0.2}, kEarthMu_m3_s2),
      0.0, kEarthMu_m3_s2);
  auto truth = [&](double t) {
    const StateEci s = orbit.stateAt(t);
    return TruthSample{std::make_pair(s.r_m, s.v_m_s),
                       Eigen::Quaterniond(R_orbital_from_frame(s.r_m, s.v_m_s))};
  };
  SynthOptions o;
  o.t1_s = 86400.0 * days - 1.0;
  return synthesizeTelemetry(truth, o, epoch);
}

/// The telemetry CSV of `days` days, written once per run (t_s and time_utc columns).
const std::string& daysFile(int days) {
  static std::map<int, std::string> files;
  auto it = files.find(days);
  if (it != files.end()) return it->second;
  const std::string path = "/tmp/vizir_bench_tm_" + std::to_string(days) + "d.csv";
  std::ofstream(path, std::ios::binary) << telemetryCsvText(daysOfTelemetry(days, demoEpoch()));
  return files[days] = path;
}

ReplayRunOptions cliOptions(const std::string& tm_path) {
  ReplayRunOptions o;
  o.telemetry_path = tm_path;
  o.epoch_utc = demoEpoch();  // what --scenario gives
  o.out_path = "/tmp/vizir_bench_replay.csv";
  return o;
}

/// Process CPU and wall seconds of f() (the best of `runs`).
struct Seconds {
  double cpu_s = 1e300, wall_s = 1e300;
};
template <class F>
Seconds timed(int runs, F&& f) {
  Seconds best;
  for (int k = 0; k < runs; ++k) {
    const std::clock_t c0 = std::clock();
    const auto w0 = std::chrono::steady_clock::now();
    f();
    best.wall_s = std::min(best.wall_s, std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count());
    best.cpu_s = std::min(best.cpu_s, double(std::clock() - c0) / CLOCKS_PER_SEC);
  }
  return best;
}

/// The core's work on one day in memory: build the replay and sample it at every second.
void coreOneDay(const Telemetry& tm) {
  const TelemetryReplay rp = TelemetryReplay::build(tm);
  double sum = 0.0;
  for (double t = 0.0; t < 86399.0; t += 1.0) sum += rp.at(t).eci.r_m.x();
  benchmark::DoNotOptimize(sum);
}

void BM_ReplayOneDayAt1Hz(benchmark::State& state) {
  const Telemetry tm = daysOfTelemetry(1, std::nullopt);
  for (auto _ : state) coreOneDay(tm);
  state.SetItemsProcessed(state.iterations() * 86400);
}
BENCHMARK(BM_ReplayOneDayAt1Hz)->Unit(benchmark::kMillisecond);

void BM_ReplayCli(benchmark::State& state) {
  const int days = static_cast<int>(state.range(0));
  const ReplayRunOptions o = cliOptions(daysFile(days));
  static const Seconds core = [] {
    const Telemetry tm = daysOfTelemetry(1, std::nullopt);
    return timed(3, [&] { coreOneDay(tm); });
  }();
  size_t rows = 0;
  Seconds cli{0.0, 0.0};
  for (auto _ : state) {
    const Seconds one = timed(1, [&] { rows = runReplay(o).rows; });
    cli.cpu_s += one.cpu_s;
    cli.wall_s += one.wall_s;
  }
  std::remove(o.out_path.c_str());
  const double n = static_cast<double>(state.iterations());
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * rows));
  state.counters["rows"] = static_cast<double>(rows);
  state.counters["cpu_x_core"] = cli.cpu_s / n / (days * core.cpu_s);
  state.counters["wall_x_core"] = cli.wall_s / n / (days * core.wall_s);
}
BENCHMARK(BM_ReplayCli)->Arg(1)->Arg(10)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();

void BM_ReplayStage(benchmark::State& state) {
  const int stage = static_cast<int>(state.range(0));
  const std::string& path = daysFile(1);
  const ReplayRunOptions o = cliOptions(path);
  Telemetry tm = readTelemetryFile(path, o.epoch_utc);
  const TelemetryReplay rp = TelemetryReplay::build(tm, o.replay);
  const std::vector<double> times = outputTimes(rp.t0_s(), rp.t1_s(), 1.0);
  std::vector<ReplaySample> samples;
  if (stage == 3)
    for (double t : times) samples.push_back(rp.at(t));
  const MissionClock clock(*rp.epochUtc());
  for (auto _ : state) {
    if (stage == 0) {
      benchmark::DoNotOptimize(readTelemetryFile(path, o.epoch_utc).samples.size());
    } else if (stage == 1) {
      benchmark::DoNotOptimize(TelemetryReplay::build(tm, o.replay).t1_s());
    } else if (stage == 2) {
      double sum = 0.0;
      for (double t : times) sum += rp.at(t).sun_eci.x();
      benchmark::DoNotOptimize(sum);
    } else {
      CsvRow row;
      size_t bytes = 0;
      for (const ReplaySample& s : samples) {
        row.clear();
        appendReplayCsvRow(row, s, &clock);
        bytes += row.text().size();
      }
      benchmark::DoNotOptimize(bytes);
    }
  }
  static const char* names[] = {"read CSV", "build replay", "sample", "format rows"};
  state.SetLabel(names[stage]);
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * times.size()));
}
BENCHMARK(BM_ReplayStage)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);

}  // namespace
