// vizir-cli synth-telemetry SCENARIO --out tm.csv [--period-s P] [--noise-position-m N]
//   [--noise-velocity-m-s N] [--noise-attitude-arcsec N] [--gaps A:B,C:D] [--seed S] [--sign-flips]
#include "app/cli/command.hpp"
#include "app/cli/plan_report.hpp"
#include "app/cli/progress_printer.hpp"
#include "app/cli/telemetry_input.hpp"
#include "core/guidance/guidance_plan.hpp"
#include "core/io/run_files.hpp"
#include "core/mission/mission_json.hpp"
#include "core/telemetry/synthesizer.hpp"
#include "core/telemetry/telemetry_csv.hpp"
#include "core/util/errors.hpp"

namespace vizir::cli {
namespace {

int runSynth(const std::vector<std::string>& argv) {
  std::set<std::string> value_options = synthValueOptions();
  value_options.insert("out");
  const Args args(argv, value_options, {"sign-flips"});
  if (args.positional().size() != 1)
    throw InputError("usage: vizir-cli synth-telemetry SCENARIO --out tm.csv (see --help)");
  SynthOptions o = synthOptionsFromArgs(args);
  const std::string out_path = args.value("out").value_or("tm.csv");
  RunFiles files;
  files.input(args.positional()[0]);
  files.output("out", out_path);
  const Mission mission = loadMissionWithRoutes(args.positional()[0]);
  const auto plan = computePlanOf(mission, args.positional()[0], {}, terminalProgress("synth-telemetry"));
  endProgress();
  o.t0_s = plan->routes().front().t0_s;
  o.t1_s = plan->routes().back().t1_s;
  checkOutputRows((o.t1_s - o.t0_s) / o.period_s + 1.0, "period-s",
                  "telemetry every " + std::to_string(o.period_s) + " s");
  const auto& m = mission.camera.mount_quat_cam_from_body;
  const Eigen::Quaterniond q_cam_from_body = Eigen::Quaterniond(m[0], m[1], m[2], m[3]).normalized();
  auto truth = [&](double t) {
    TruthSample x;
    const StateEci s = plan->environment().ephemeris().stateAt(t);
    x.r_v_eci = std::make_pair(s.r_m, s.v_m_s);
    for (const RouteGuidance& r : plan->routes())
      if (t >= r.t0_s && t <= r.t1_s)
        x.q_body_from_eci = q_cam_from_body.conjugate() * plan->sample(r, t).q_cam_from_eci;
    return x;
  };
  const Telemetry tm = synthesizeTelemetry(truth, o, missionEpochUtc(mission));
  files.write(out_path, telemetryCsvText(tm));
  files.commit();
  return 0;
}

const CommandRegistration kSynth{Command{
    "synth-telemetry", "synthetic telemetry (CSV) from the guidance plan, with noise and gaps",
    "usage: vizir-cli synth-telemetry SCENARIO [--out tm.csv] [--period-s P]\n"
    "         [--noise-position-m 5] [--noise-velocity-m-s 0.05] [--noise-attitude-arcsec 10]\n"
    "         [--gaps FROM:TO,...] [--seed S] [--sign-flips]\n\n"
    "Samples the scenario's orbit and guidance attitude (q_body_from_eci through the camera\n"
    "mount) every P seconds (default 1) from the first route's start to the last route's end,\n"
    "adds white Gaussian noise per axis (GNSS position and velocity, star-tracker attitude),\n"
    "leaves out the gaps (seconds from the epoch) and, with --sign-flips, negates random\n"
    "quaternions. Between routes the attitude fields are empty (no guidance there). The CSV\n"
    "is the telemetry format of doc/formats.md, ready for `vizir-cli replay`.\n",
    runSynth}};

}  // namespace
}  // namespace vizir::cli
