#include "app/cli/command.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <iostream>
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

namespace {

void printHelp(std::ostream& os) {
  os << "usage: vizir-cli SUBCOMMAND SCENARIO [options]\n"
        "       vizir-cli SUBCOMMAND --help\n\n"
        "Headless batch tool of Vizir, attitude guidance for scanning Earth-observation "
        "satellites.\n\nsubcommands:\n";
  for (const auto& [name, c] : commandRegistry())
    os << "  " << name << std::string(name.size() < 12 ? 12 - name.size() : 1, ' ') << c.summary
       << "\n";
  os << "\nexit status: 0 done, 2 bad input (message on stderr, nothing written), "
        "1 internal failure (README: Exit status, outputs and limits)\n";
}

}  // namespace

int runCli(const std::vector<std::string>& args) {
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    printHelp(std::cout);
    return args.empty() ? 2 : 0;
  }
  auto& reg = commandRegistry();
  auto it = reg.find(args[0]);
  if (it == reg.end()) {
    std::cerr << "vizir-cli: unknown subcommand '" << args[0] << "'\n";
    printHelp(std::cerr);
    return 2;
  }
  std::vector<std::string> rest(args.begin() + 1, args.end());
  for (const auto& a : rest)
    if (a == "--help" || a == "-h") {
      std::cout << it->second.usage;
      return 0;
    }
  try {
    return it->second.run(rest);
  } catch (const InputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "vizir-cli " << args[0] << ": internal failure: " << e.what() << "\n";
    return 1;
  }
}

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

std::pair<int, int> Args::shard(const std::string& key) const {
  const auto text = value(key);
  if (!text) return {0, 1};
  const size_t slash = text->find('/');
  auto bad = [&] { return InputError("option --" + key + ": '" + *text + "' is not i/n with 0 <= i < n"); };
  if (slash == std::string::npos) throw bad();
  try {
    size_t a = 0, b = 0;
    const int i = std::stoi(text->substr(0, slash), &a);
    const int n = std::stoi(text->substr(slash + 1), &b);
    if (a != slash || b != text->size() - slash - 1 || n < 1 || i < 0 || i >= n) throw bad();
    return {i, n};
  } catch (const std::logic_error&) {
    throw bad();
  }
}

}  // namespace vizir::cli
