#include "core/replay/replay_run.hpp"

#include <algorithm>
#include <optional>
#include <ostream>

#include "core/io/atomic_file.hpp"
#include "core/mission/mission_limits.hpp"
#include "core/telemetry/attitude_frame.hpp"
#include "core/telemetry/replay_csv.hpp"
#include "core/telemetry/telemetry_file.hpp"
#include "core/util/errors.hpp"
#include "core/util/ordered_blocks.hpp"

namespace vizir {

ReplayRunReport runReplay(const ReplayRunOptions& o) {
  Telemetry tm = readTelemetryFile(o.telemetry_path, o.epoch_utc);
  if (o.attitude_path) {
    const Telemetry att = readTelemetryFile(*o.attitude_path, o.epoch_utc ? o.epoch_utc : tm.epoch_utc);
    tm = mergeTelemetry(std::move(tm), att);
  }
  tm = attitudeToBody(std::move(tm), o.q_cam_from_body, o.mount_hint);
  const TelemetryReplay replay = TelemetryReplay::build(std::move(tm), o.replay);
  double period = 1.0;
  for (const ReplayBlockSummary* s : {&replay.positionSummary(), &replay.attitudeSummary()})
    if (s->samples && s->period_s > 0.0) period = std::min(period == 1.0 ? s->period_s : period, s->period_s);
  const double step = o.step_s.value_or(period);
  const double rows = (replay.t1_s() - replay.t0_s()) / step + 1.0;
  if (!(rows <= kMaxOutputRows))
    throw InputError("option --step: the replay from t = " + std::to_string(replay.t0_s()) + " to " +
                     std::to_string(replay.t1_s()) + " s every " + std::to_string(step) + " s makes " +
                     std::to_string(static_cast<long long>(std::min(rows, 9e18))) +
                     " rows, beyond the limit of " +
                     std::to_string(static_cast<long long>(kMaxOutputRows)) + " (README, Limits)");
  ReplayRunReport report;
  std::optional<AtomicOutputFile> file;
  if (!o.out) file.emplace(o.out_path);
  std::ostream& out = o.out ? *o.out : file->stream();
  writeCsvHeader(out, replayCsvColumns());
  std::optional<MissionClock> clock;
  if (replay.epochUtc()) clock.emplace(*replay.epochUtc());
  // Rows in blocks, sampled and formatted on every core, written in order.
  const std::vector<double> times = outputTimes(replay.t0_s(), replay.t1_s(), step);
  constexpr size_t kBlockRows = 2048;
  const MissionClock* const utc = clock ? &*clock : nullptr;
  orderedBlocks(
      (times.size() + kBlockRows - 1) / kBlockRows, o.threads,
      [&](size_t block, std::string& text) {
        CsvRow row;  // one buffer for the block's rows
        const size_t end = std::min(times.size(), (block + 1) * kBlockRows);
        for (size_t i = block * kBlockRows; i < end; ++i) {
          row.clear();
          appendReplayCsvRow(row, replay.at(times[i]), utc);
          text += row.text();
          text += '\n';
        }
      },
      [&](const std::string& text) { out.write(text.data(), static_cast<std::streamsize>(text.size())); });
  report.rows = times.size();
  if (file) file->commit();
  report.position = replay.positionSummary();
  report.attitude = replay.attitudeSummary();
  report.events = replay.events();
  return report;
}

}  // namespace vizir
