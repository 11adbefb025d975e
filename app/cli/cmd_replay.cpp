// vizir-cli replay TELEMETRY [--attitude AEM] [--scenario S] [--smooth none|auto] [--step S]
//                  [--max-gap-s G] --out replay.csv
#include <cstdio>
#include <iostream>

#include "app/cli/command.hpp"
#include "app/cli/telemetry_input.hpp"
#include "core/io/run_files.hpp"
#include "core/mission/mission_json.hpp"
#include "core/simulation/plan_reference.hpp"
#include "core/replay/replay_run.hpp"
#include "core/util/errors.hpp"

namespace vizir::cli {
namespace {

void printSummary(const char* block, const ReplayBlockSummary& s) {
  if (!s.samples) return;
  std::fprintf(stderr, "replay: %s: %zu samples, period %.6g s, %zu run(s) (gaps > %.6g s), %zu outlier(s), %s\n",
               block, s.samples, s.period_s, s.runs, s.max_gap_s, s.outliers,
               s.smoothed ? "smoothed" : "not smoothed");
}

int runReplay(const std::vector<std::string>& argv) {
  const Args args(argv, {"out", "step", "scenario", "smooth", "max-gap-s", "attitude"}, {});
  if (args.positional().size() != 1)
    throw InputError("usage: vizir-cli replay TELEMETRY --out replay.csv (see --help)");
  RunFiles files;  // every input and the output declared before any computation
  files.input(args.positional()[0]);
  for (const char* in : {"attitude", "scenario"})
    if (args.has(in)) files.input(args.require(in));
  ReplayRunOptions o;
  o.telemetry_path = args.positional()[0];
  if (args.has("attitude")) o.attitude_path = args.require("attitude");
  const std::string out_path = args.value("out").value_or("replay.csv");
  files.output("out", out_path);
  if (args.has("scenario")) {
    const Mission mission = loadMission(args.require("scenario"));
    o.epoch_utc = missionEpochUtc(mission);
    o.q_cam_from_body = cameraFromBody(mission.camera);  // the mount, for INSTRUMENT_1
  }
  const std::string smooth = args.value("smooth").value_or("auto");
  if (smooth != "auto" && smooth != "none")
    throw InputError("--smooth: expected auto or none, got '" + smooth + "'");
  o.replay.smooth = smooth == "auto";
  if (args.has("max-gap-s")) o.replay.max_gap_s = args.number("max-gap-s", 0.0, 1e-6, 1e9);
  if (args.has("step")) o.step_s = args.number("step", 1.0, 1e-4, 86400.0);
  o.out = &files.stream(out_path);
  const ReplayRunReport report = vizir::runReplay(o);
  files.commit();
  printSummary("position", report.position);
  printSummary("attitude", report.attitude);
  const size_t shown = std::min<size_t>(report.events.size(), 200);
  for (size_t i = 0; i < shown; ++i) {
    const ReplayEvent& e = report.events[i];
    if (e.whole_series) {
      std::fprintf(stderr, "replay: %s\n", e.message.c_str());
      continue;
    }
    std::fprintf(stderr, "replay: t = %.6f s%s: %s\n", e.t_s,
                 e.line ? (" (line " + std::to_string(e.line) + ")").c_str() : "", e.message.c_str());
  }
  if (shown < report.events.size())
    std::fprintf(stderr, "replay: ... and %zu more\n", report.events.size() - shown);
  return 0;
}

const CommandRegistration kReplay{Command{
    "replay", "telemetry in (CSV, CCSDS OEM/AEM), smoothed and interpolated motion out (CSV)",
    "usage: vizir-cli replay TELEMETRY [--attitude AEMFILE] [--scenario S] [--smooth auto|none]\n"
    "                        [--step S] [--max-gap-s G] [--out replay.csv]\n\n"
    "TELEMETRY is a telemetry CSV (doc/formats.md), a CCSDS OEM or a CCSDS AEM (KVN or XML), told apart\n"
    "by the first line; --attitude adds a second file (typically an AEM beside an OEM).\n"
    "--scenario supplies the epoch (t_s counts from it; needed to put relative CSV times on\n"
    "the calendar) and the camera mount: an AEM's SC_BODY_n attitude is the spacecraft body's,\n"
    "INSTRUMENT_1 the camera's (what guidance/simulate --format aem write), turned into the\n"
    "body through camera.mount_quat_cam_from_body, so it needs --scenario; other body frames\n"
    "(SENSOR_n, STAR_TRACKER_n, ...) are refused. CSV attitudes are the body's.\n"
    "--smooth auto (default): 001's sliding least-squares smoothing with outlier rejection;\n"
    "none: the samples as they are. Then positions are interpolated orbit-aware\n"
    "(two-body + J2 from both neighbouring samples, blended) and attitudes by a C2 spline of\n"
    "MRPs. --step: output step (default: the telemetry period). --max-gap-s: longer gaps are\n"
    "left empty with gap = 1 (default 3 periods). Gaps, outliers, duplicates, out-of-order\n"
    "times, sign flips and dropped samples are reported on stderr with their times.\n"
    "replay.csv: the columns of doc/formats.md (t_s ... gap), then ours: q_orbital_from_eci_w,x,y,z\n"
    "(the orbital frame of seed 002 §2.1.4 by TRIAD from r, v: X_o forward, Y_o radial, Z_o the\n"
    "negative orbit normal; empty without a position), sun_eci_x,y,z and moon_eci_x,y,z (unit\n"
    "directions; the Sun geocentric, the Moon from the spacecraft), sun_orbital_x,y,z and\n"
    "moon_orbital_x,y,z (the same in orbital axes); empty without a position or an epoch.\n",
    runReplay}};

}  // namespace
}  // namespace vizir::cli
