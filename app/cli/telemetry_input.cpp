#include "app/cli/telemetry_input.hpp"

#include <sstream>

#include "core/util/errors.hpp"

namespace vizir::cli {

JulianDate2 missionEpochUtc(const Mission& mission) {
  const auto cal = parseUtcIso8601(mission.epoch_utc);
  const auto jd = cal ? utcToJulianDate(*cal) : std::nullopt;
  if (!jd) throw InputError("epoch_utc: '" + mission.epoch_utc + "' is not an ISO 8601 UTC time");
  return *jd;
}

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

}  // namespace

std::set<std::string> synthValueOptions() {
  return {"period-s", "noise-position-m", "noise-velocity-m-s", "noise-attitude-arcsec", "gaps", "seed"};
}

SynthOptions synthOptionsFromArgs(const Args& args) {
  SynthOptions o;
  o.period_s = args.number("period-s", 1.0, 1e-3, 86400.0);
  o.noise_position_m = args.number("noise-position-m", 5.0, 0.0, 1e7);
  o.noise_velocity_m_s = args.number("noise-velocity-m-s", 0.05, 0.0, 1e4);
  o.noise_attitude_arcsec = args.number("noise-attitude-arcsec", 10.0, 0.0, 1e6);
  if (args.has("gaps")) o.gaps_s = parseGaps(args.require("gaps"));
  o.seed = static_cast<unsigned>(args.integer("seed", 1, 0, 1 << 30));
  o.random_sign_flips = args.has("sign-flips");
  return o;
}

}  // namespace vizir::cli
