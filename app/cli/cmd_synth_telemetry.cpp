// vizir-cli synth-telemetry SCENARIO --out tm.csv [--period-s P] [--noise-position-m N]
//   [--noise-velocity-m-s N] [--noise-attitude-arcsec N] [--gaps A:B,C:D] [--seed S] [--sign-flips]
#include <sstream>

#include "app/cli/command.hpp"
#include "app/cli/progress_printer.hpp"
#include "app/cli/telemetry_input.hpp"
#include "core/guidance/guidance_plan.hpp"
#include "core/io/atomic_file.hpp"
#include "core/mission/mission_json.hpp"
#include "core/telemetry/synthesizer.hpp"
#include "core/telemetry/telemetry_csv.hpp"
#include "core/util/errors.hpp"

namespace vizir::cli {
namespace {

std::vector<std::pair<double, double>> parseGaps(const std::string& text) {
  std::vector<std::pair<double, double>> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    const auto colon = item.find(':');
    try {
      if (colon == std::string::npos) throw std::invalid_argument("no colon");
      size_t used = 0;
      const double a = std::stod(item.substr(0, colon), &used);
      const double b = std::stod(item.substr(colon + 1));
      if (!(b > a)) throw std::invalid_argument("empty");
      out.emplace_back(a, b);
    } catch (const std::exception&) {
      throw InputError("--gaps: '" + item + "' is not FROM_S:TO_S with TO_S > FROM_S");
    }
  }
  return out;
}

int runSynth(const std::vector<std::string>& argv) {
  const Args args(argv, {"out", "period-s", "noise-position-m", "noise-velocity-m-s",
                         "noise-attitude-arcsec", "gaps", "seed"},
                  {"sign-flips"});
  if (args.positional().size() != 1)
    throw InputError("usage: vizir-cli synth-telemetry SCENARIO --out tm.csv (see --help)");
  const Mission mission = loadMission(args.positional()[0]);
  SynthOptions o;
  o.period_s = args.number("period-s", 1.0, 1e-3, 86400.0);
  o.noise_position_m = args.number("noise-position-m", 5.0, 0.0, 1e7);
  o.noise_velocity_m_s = args.number("noise-velocity-m-s", 0.05, 0.0, 1e4);
  o.noise_attitude_arcsec = args.number("noise-attitude-arcsec", 10.0, 0.0, 1e6);
  if (args.has("gaps")) o.gaps_s = parseGaps(args.require("gaps"));
  o.seed = static_cast<unsigned>(args.integer("seed", 1, 0, 1 << 30));
  o.random_sign_flips = args.has("sign-flips");
  const auto plan = GuidancePlan::compute(mission, {}, terminalProgress("synth-telemetry"));
  endProgress();
  if (plan->routes().empty()) throw InputError(args.positional()[0] + ": no routes to synthesise");
  o.t0_s = plan->routes().front().t0_s;
  o.t1_s = plan->routes().back().t1_s;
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
  writeFileAtomic(args.value("out").value_or("tm.csv"), telemetryCsvText(tm));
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
    "is the telemetry format of interfaces.md, ready for `vizir-cli replay`.\n",
    runSynth}};

}  // namespace
}  // namespace vizir::cli
