#include "app/cli/command.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <unistd.h>

#include "core/mission/mission_limits.hpp"
#include "core/util/errors.hpp"

namespace vizir::cli {

std::map<std::string, Command>& commandRegistry() {
  static std::map<std::string, Command> registry;
  return registry;
}

void checkOutputRows(double rows, const std::string& option, const std::string& what) {
  if (!(rows <= kMaxOutputRows))
    throw InputError("option --" + option + ": " + what + " makes " +
                     std::to_string(static_cast<long long>(std::min(rows, 9e18))) +
                     " rows, beyond the limit of " + std::to_string(static_cast<long long>(kMaxOutputRows)) +
                     " (README, Limits)");
}

bool stderrIsTerminal() { return ::isatty(2) == 1; }

Args::Args(const std::vector<std::string>& argv, const std::set<std::string>& value_options,
           const std::set<std::string>& flag_options) {
  for (size_t i = 0; i < argv.size(); ++i) {
    const std::string& a = argv[i];
    if (a.rfind("--", 0) != 0 || a == "-") {
      positional_.push_back(a);
      continue;
    }
    std::string key = a.substr(2), val;
    const size_t eq = key.find('=');
    const bool inline_value = eq != std::string::npos;
    if (inline_value) {
      val = key.substr(eq + 1);
      key = key.substr(0, eq);
    }
    if (flag_options.count(key)) {
      if (inline_value) throw InputError("option --" + key + " takes no value");
      flags_.insert(key);
    } else if (value_options.count(key)) {
      if (!inline_value) {
        if (i + 1 >= argv.size()) throw InputError("option --" + key + " needs a value");
        val = argv[++i];
      }
      values_[key] = val;
    } else {
      throw InputError("unknown option --" + key + " (see --help)");
    }
  }
}

std::optional<std::string> Args::value(const std::string& key) const {
  auto it = values_.find(key);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

std::string Args::require(const std::string& key) const {
  auto v = value(key);
  if (!v) throw InputError("option --" + key + " is required");
  return *v;
}

double Args::number(const std::string& key, double fallback, double min_value,
                    double max_value) const {
  auto v = value(key);
  if (!v) return fallback;
  char* end = nullptr;
  const double x = std::strtod(v->c_str(), &end);
  if (v->empty() || *end != '\0' || !std::isfinite(x))
    throw InputError("option --" + key + ": '" + *v + "' is not a number");
  if (x < min_value || x > max_value)
    throw InputError("option --" + key + ": " + *v + " is outside [" + std::to_string(min_value) +
                     ", " + std::to_string(max_value) + "]");
  return x;
}

int Args::integer(const std::string& key, int fallback, int min_value, int max_value) const {
  auto v = value(key);
  if (!v) return fallback;
  char* end = nullptr;
  const long x = std::strtol(v->c_str(), &end, 10);
  if (v->empty() || *end != '\0')
    throw InputError("option --" + key + ": '" + *v + "' is not a whole number");
  if (x < min_value || x > max_value)
    throw InputError("option --" + key + ": " + *v + " is outside [" + std::to_string(min_value) +
                     ", " + std::to_string(max_value) + "]");
  return static_cast<int>(x);
}

}  // namespace vizir::cli
