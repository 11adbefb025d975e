// What `vizir-cli replay` does, as one function the CLI and the benchmark share (one code path
// measured): read the telemetry file and the optional attitude file (telemetry_file.hpp, any
// format it reads), turn the attitudes into the body's (attitude_frame.hpp), build the replay
// (replay.hpp; the file's samples are released once cleaned) and write replay.csv atomically
// (replay_csv.hpp) at every step over the replay's span, the rows made in blocks on every core
// (ordered_blocks.hpp) and written in order: the same bytes as one thread writes. Throws
// InputError as the CLI reports it.
#pragma once

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "core/telemetry/replay.hpp"

namespace vizir {

struct ReplayRunOptions {
  static ReplayOptions denseOutput() {
    ReplayOptions o;
    o.sky_table = true;
    return o;
  }
  std::string telemetry_path;
  std::optional<std::string> attitude_path;  ///< a second file (typically an AEM beside an OEM)
  std::optional<JulianDate2> epoch_utc;      ///< the scenario's (relative CSV times)
  std::optional<Eigen::Quaterniond> q_cam_from_body;  ///< the scenario's mount (INSTRUMENT_1)
  std::string mount_hint = "give --scenario S (the mission the file belongs to)";
  ReplayOptions replay = denseOutput();  ///< with the Sun and Moon tabulated (sky_table)
  std::optional<double> step_s;  ///< default: the shortest block period, at most 1 s
  int threads = 0;  ///< the rows are sampled and formatted on this many threads (0: every core)
  std::string out_path = "replay.csv";  ///< written atomically when `out` is not given
  std::ostream* out = nullptr;  ///< the caller's stream (the CLI's RunFiles temporary; it commits)
};

struct ReplayRunReport {
  ReplayBlockSummary position, attitude;
  std::vector<ReplayEvent> events;
  size_t rows = 0;
};

ReplayRunReport runReplay(const ReplayRunOptions& options);

}  // namespace vizir
