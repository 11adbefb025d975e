// The vizir-cli subcommand registry and argument parsing. Each subcommand lives in its own file
// and registers itself with a static `CommandRegistration`.
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace vizir::cli {

/// Parsed command line of one subcommand: positionals and `--key value` / `--flag` options.
class Args {
 public:
  /// Parses argv after the subcommand name. `value_options` take a value, `flag_options` none;
  /// anything else starting with `--` is an InputError naming it.
  Args(const std::vector<std::string>& argv, const std::set<std::string>& value_options,
       const std::set<std::string>& flag_options);

  const std::vector<std::string>& positional() const { return positional_; }
  bool has(const std::string& key) const { return values_.count(key) > 0 || flags_.count(key) > 0; }
  std::optional<std::string> value(const std::string& key) const;
  std::string require(const std::string& key) const;  ///< InputError if missing
  /// Number option: InputError naming the option if it is not a finite number or out of range.
  double number(const std::string& key, double fallback, double min_value, double max_value) const;
  int integer(const std::string& key, int fallback, int min_value, int max_value) const;
  /// The same, nullopt when the option is absent (e.g. --route N).
  std::optional<int> optionalInteger(const std::string& key, int min_value, int max_value) const {
    if (!has(key)) return std::nullopt;
    return integer(key, min_value, min_value, max_value);
  }
  /// `--KEY i/n` (0 <= i < n): this run's part of a job split in n (Monte Carlo runs, frames);
  /// {0, 1} when absent; InputError naming the option otherwise.
  std::pair<int, int> shard(const std::string& key) const;

 private:
  std::vector<std::string> positional_;
  std::map<std::string, std::string> values_;
  std::set<std::string> flags_;
};

struct Command {
  std::string name;
  std::string summary;  ///< one line for `vizir-cli --help`
  std::string usage;    ///< full text for `vizir-cli NAME --help`
  std::function<int(const std::vector<std::string>& argv)> run;
};

std::map<std::string, Command>& commandRegistry();

struct CommandRegistration {
  explicit CommandRegistration(Command c) { commandRegistry()[c.name] = std::move(c); }
};

/// Work limit of an output (core/mission/mission_limits.hpp): InputError "option --OPTION: WHAT
/// makes N rows, beyond the limit of kMaxOutputRows (README, Limits)" when `rows` exceeds it.
void checkOutputRows(double rows, const std::string& option, const std::string& what);

/// vizir-cli's whole command line after the program name: help, dispatch to the subcommand, and
/// the exit status: 0 done, 2 bad input (InputError: its message on stderr), 1 internal failure
/// (any other exception, "internal failure: ..."). main() is this; the command fuzzer calls it.
int runCli(const std::vector<std::string>& args);

/// True when stderr is a terminal (progress is shown only then).
bool stderrIsTerminal();

}  // namespace vizir::cli
