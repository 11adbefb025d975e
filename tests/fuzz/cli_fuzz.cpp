// Mutation fuzz of the commands that read a scenario: mutants of valid scenarios go
// through `vizir-cli check`, `guidance` and `simulate` as a user would run them: vizir-cli's own
// runCli (app/cli/command.hpp: the dispatch, the subcommands and the exit-status mapping of
// main) in a forked child per run, so a crash is a signal and shared state cannot leak between
// runs. Every run must end by itself (a per-run timeout: a hang detector, not a timing
// assertion) with status 0, or 2 with a message on stderr: never 1, never a signal.
// Also: what check refuses, guidance refuses too (one judgement).
//
// Mutations: numeric extremes (1e20, 1e-320, -0, huge integers, 1e308), numbers scaled by 10^k,
// NaN-like strings, type swaps, removed keys and elements, duplicated and emptied routes,
// nesting past the depth limit (text level), non-JSON number tokens (NaN, Infinity).
// A fresh seed each run, printed; VIZIR_FUZZ_SEED=S (or --seed S) reproduces a run. A failing
// mutant is kept as WORK/failure_K.json with its command.
//
// Usage: cli_fuzz --work DIR [--mutants N] [--simulations M] [--seed S] [--timeout-s T]
//                 [--verbose] SCENARIO.json...
#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/cli/command.hpp"
#include "fuzz_support.hpp"
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

namespace {

using vizir::fuzz::Rng;
using vizir::fuzz::readWholeFile;

// ---- mutations ---------------------------------------------------------------------------------

/// A random node of `doc` (the root included), by a random walk.
Json* randomNode(Json& doc, Rng& rng) {
  Json* node = &doc;
  while ((node->is_object() || node->is_array()) && !node->empty() && rng.chance(75)) {
    const size_t k = rng.below(node->size());
    auto it = node->begin();
    std::advance(it, static_cast<long>(k));
    node = &*it;
  }
  return node;
}

Json extremeNumber(Rng& rng) {
  switch (rng.below(13)) {
    case 0: return 1e20;
    case 1: return -1e20;
    case 2: return 1e-320;  // subnormal
    case 3: return -0.0;
    case 4: return 0;
    case 5: return -1;
    case 6: return 2147483648LL;
    case 7: return std::uint64_t(18446744073709551615ULL);
    case 8: return 1e308;
    case 9: return -9223372036854775807LL - 1;
    case 10: return 0.49;
    case 11: return 86400.5;
    default: return 2592000.5;
  }
}

Json swappedType(Rng& rng) {
  switch (rng.below(9)) {
    case 0: return "NaN";
    case 1: return "Infinity";
    case 2: return "1e999";
    case 3: return nullptr;
    case 4: return true;
    case 5: return Json::object();
    case 6: return Json::array();
    case 7: return "";
    default: return Json::array({1, 2, 3});
  }
}

/// Every number of `doc` (the leaves a numeric mutation changes).
void numbers(Json& node, std::vector<Json*>& out) {
  if (node.is_number()) out.push_back(&node);
  if (node.is_object() || node.is_array())
    for (Json& child : node) numbers(child, out);
}

void mutateTree(Json& doc, Rng& rng) {
  std::vector<Json*> leaves;
  numbers(doc, leaves);
  if (!leaves.empty() && rng.chance(50)) {  // most mutants: one number changed, the file otherwise valid
    Json& x = *leaves[rng.below(leaves.size())];
    if (rng.chance(50)) x = extremeNumber(rng);
    else x = x.get<double>() * std::pow(10.0, double(rng.below(25)) - 12.0);
    return;
  }
  Json* node = randomNode(doc, rng);
  switch (rng.below(7)) {
    case 0: *node = extremeNumber(rng); break;
    case 1: *node = swappedType(rng); break;
    case 2:  // scale a number by 10^k
      if (node->is_number()) *node = node->get<double>() * std::pow(10.0, double(rng.below(25)) - 12.0);
      else *node = extremeNumber(rng);
      break;
    case 3:  // remove a key or an element
      if (node->is_object() && !node->empty()) {
        auto it = node->begin();
        std::advance(it, static_cast<long>(rng.below(node->size())));
        node->erase(it);
      } else if (node->is_array() && !node->empty()) {
        node->erase(rng.below(node->size()));
      }
      break;
    case 4:  // duplicate a route (same start: refused) or a later copy
      if (doc.is_object() && doc.contains("routes") && doc["routes"].is_array() && !doc["routes"].empty()) {
        Json& routes = doc["routes"];
        Json copy = routes[rng.below(routes.size())];
        if (rng.chance(50) && copy.is_object() && copy.contains("start_s") && copy["start_s"].is_number())
          copy["start_s"] = routes.back().value("start_s", 0.0) + 200.0 + double(rng.below(5000));
        routes.push_back(copy);
      }
      break;
    case 5:  // empty the routes
      if (doc.is_object()) doc["routes"] = Json::array();
      break;
    default:  // a whole section replaced by another type
      if (doc.is_object() && !doc.empty()) {
        auto it = doc.begin();
        std::advance(it, static_cast<long>(rng.below(doc.size())));
        it.value() = swappedType(rng);
      }
      break;
  }
}

/// Text-level mutations the tree cannot express: deep nesting, non-JSON number tokens.
std::string mutateText(std::string text, Rng& rng) {
  const size_t colon = text.find(':', rng.below(text.size()));
  if (colon == std::string::npos) return text;
  switch (rng.below(3)) {
    case 0: {  // nest the value after a colon 63 (accepted by the depth rule), 65 or 100000 deep
      const size_t depth = std::vector<size_t>{63, 65, 100000}[rng.below(3)];
      text.insert(colon + 1, std::string(depth, '['));
      const size_t end = text.find_first_of(",}", colon + 1 + depth);
      text.insert(end == std::string::npos ? text.size() : end, std::string(depth, ']'));
      return text;
    }
    case 1: {
      static const char* const kTokens[] = {"NaN", "Infinity", "-Infinity", "1e999", "-1e999",
                                            "0x10", "1e-400", "00", "-"};
      const size_t end = text.find_first_of(",}", colon + 1);
      if (end == std::string::npos) return text;
      text.replace(colon + 1, end - colon - 1, kTokens[rng.below(sizeof kTokens / sizeof *kTokens)]);
      return text;
    }
    default:
      text.resize(rng.below(text.size()));  // truncated
      return text;
  }
}

std::string mutant(const std::string& base, Rng& rng) {
  if (rng.chance(15)) return mutateText(base, rng);
  Json doc = Json::parse(base);
  const int ops = rng.chance(70) ? 1 : 2 + static_cast<int>(rng.below(2));
  for (int k = 0; k < ops; ++k) mutateTree(doc, rng);
  return doc.dump(2);
}

/// The closed loop's span over the step, as check estimates it, to keep the fuzz's simulations
/// small: mutants whose simulation would take more than `max_steps` are checked and guided only.
bool smallSimulation(const std::string& text, double max_steps) {
  Json doc;
  try {
    doc = Json::parse(text);
  } catch (const std::exception&) {
    return false;
  }
  try {
    const double step = doc.value("simulation", Json::object()).value("step_s", 0.01);
    double t0 = 1e300, t1 = -1e300;
    for (const Json& r : doc.at("routes")) {
      const double s = r.at("start_s").get<double>();
      t0 = std::min(t0, s);
      t1 = std::max(t1, s + r.value("duration_s", 900.0));
    }
    return step > 0.0 && (t1 - t0) / step <= max_steps;
  } catch (const std::exception&) {
    return true;  // the file is refused before any step: cheap
  }
}

// ---- running the CLI -------------------------------------------------------------------------

struct Outcome {
  int status = -1;  ///< exit status, or -1 when killed by a signal or the timeout
  int signal = 0;
  bool timed_out = false;
  std::string err;
};

Outcome run(const std::vector<std::string>& argv, const fs::path& work, double timeout_s) {
  const fs::path out_file = work / "stdout.txt", err_file = work / "stderr.txt";
  std::fflush(nullptr);  // the child's freopen would write our buffered output again
  pid_t pid = ::fork();
  // A fork refused for lack of resources (EAGAIN on a loaded machine) is retried: waitpid(-1)
  // below would otherwise reap any child, or none, and report a run that never happened.
  for (int attempt = 0; pid < 0 && attempt < 50; ++attempt) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    pid = ::fork();
  }
  if (pid < 0) {
    Outcome o;
    o.err = std::string("fork failed: ") + std::strerror(errno);
    return o;
  }
  if (pid == 0) {
    std::freopen(out_file.c_str(), "w", stdout);
    std::freopen(err_file.c_str(), "w", stderr);
    const int rc = vizir::cli::runCli(std::vector<std::string>(argv.begin() + 1, argv.end()));
    std::fflush(nullptr);
    std::_Exit(rc);
  }
  Outcome o;
  const auto start = std::chrono::steady_clock::now();
  int status = 0;
  while (true) {
    const pid_t done = ::waitpid(pid, &status, WNOHANG);
    if (done == pid) break;
    if (done < 0 && errno != EINTR) {  // the child is gone without a status: not a result
      o.err = std::string("waitpid failed: ") + std::strerror(errno);
      return o;
    }
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > timeout_s) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      o.timed_out = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (!o.timed_out) {
    if (WIFEXITED(status)) o.status = WEXITSTATUS(status);
    if (WIFSIGNALED(status)) o.signal = WTERMSIG(status);
  }
  o.err = readWholeFile(err_file);
  return o;
}

std::string describe(const Outcome& o) {
  if (o.timed_out) return "no end within the timeout (a hang)";
  if (o.signal) return "killed by signal " + std::to_string(o.signal);
  return "exit status " + std::to_string(o.status);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string cli = "vizir-cli";
  fs::path work;
  size_t mutants = 300, simulations = 12;
  double timeout_s = 600.0;
  std::optional<uint64_t> seed;
  bool verbose = false;
  if (const char* env = std::getenv("VIZIR_FUZZ_SEED")) seed = std::strtoull(env, nullptr, 10);
  std::vector<std::string> inputs;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&] { return i + 1 < argc ? std::string(argv[++i]) : std::string(); };
    if (a == "--work") work = value();
    else if (a == "--mutants") mutants = std::strtoull(value().c_str(), nullptr, 10);
    else if (a == "--simulations") simulations = std::strtoull(value().c_str(), nullptr, 10);
    else if (a == "--timeout-s") timeout_s = std::strtod(value().c_str(), nullptr);
    else if (a == "--seed") seed = std::strtoull(value().c_str(), nullptr, 10);
    else if (a == "--verbose") verbose = true;
    else inputs.push_back(a);
  }
  if (work.empty() || inputs.empty()) {
    std::fprintf(stderr, "usage: cli_fuzz --work DIR [--mutants N] [--simulations M] [--seed S] "
                         "[--timeout-s T] [--verbose] SCENARIO.json...\n");
    return 2;
  }
  if (!seed) seed = vizir::fuzz::freshSeed();
  std::printf("cli_fuzz: seed %llu (reproduce with VIZIR_FUZZ_SEED=%llu)\n", (unsigned long long)*seed,
              (unsigned long long)*seed);
  std::fflush(stdout);
  fs::create_directories(work);
  std::vector<std::string> corpus;
  for (const std::string& in : inputs) corpus.push_back(readWholeFile(in));

  Rng rng{*seed};
  const fs::path scenario = work / "mutant.json";
  size_t failures = 0, accepted = 0, simulated = 0, guided_ok = 0;
  auto fail = [&](const std::string& text, const std::vector<std::string>& cmd, const Outcome& o,
                  const std::string& why) {
    const fs::path kept = work / ("failure_" + std::to_string(failures++) + ".json");
    std::ofstream(kept, std::ios::binary) << text;
    std::string line;
    for (const std::string& a : cmd) line += a + " ";
    std::printf("FAIL: %s: %s\n  command: %s\n  mutant kept as %s\n  stderr: %.600s\n", why.c_str(),
                describe(o).c_str(), line.c_str(), kept.c_str(), o.err.c_str());
  };
  // 0 or 2 with a message naming the file (or the option): anything else is a failure.
  auto expectClean = [&](const std::string& text, const std::vector<std::string>& cmd, const Outcome& o) {
    if (o.timed_out || o.signal || (o.status != 0 && o.status != 2)) {
      fail(text, cmd, o, "not 0 or 2");
      return false;
    }
    if (o.status == 2 && o.err.find_first_not_of(" \n") == std::string::npos) {
      fail(text, cmd, o, "exit 2 without a message");
      return false;
    }
    return true;
  };

  for (size_t i = 0; i < mutants; ++i) {
    const std::string text = mutant(corpus[rng.below(corpus.size())], rng);
    std::ofstream(scenario, std::ios::binary | std::ios::trunc) << text;
    const std::vector<std::string> check{cli, "check", scenario.string()};
    const Outcome c = run(check, work, timeout_s);
    if (!expectClean(text, check, c)) continue;
    if (c.status == 2 && c.err.find(scenario.string()) == std::string::npos)
      fail(text, check, c, "check's message does not name the file");
    accepted += c.status == 0;
    const std::vector<std::string> guidance{cli, "guidance", scenario.string(), "--step", "5", "--out",
                                            (work / "guidance.csv").string()};
    const Outcome g = run(guidance, work, timeout_s);
    if (!expectClean(text, guidance, g)) continue;
    if (c.status == 2 && g.status != 2) {
      // Said with both runs repeated, so the report shows whether the disagreement is the code's
      // (it repeats) or the run's (a resource failure of the machine, shown by its message).
      const Outcome c2 = run(check, work, timeout_s), g2 = run(guidance, work, timeout_s);
      fail(text, guidance, g,
           "check refused the file, guidance did not (repeated: check " + describe(c2) + ", guidance " +
               describe(g2) + (g2.err.empty() ? std::string() : ": " + g2.err.substr(0, 300)) + ")");
    }
    guided_ok += g.status == 0;
    if (verbose && c.status == 0 && g.status == 2) {
      const fs::path kept = work / ("refused_" + std::to_string(i) + ".json");
      std::ofstream(kept, std::ios::binary) << text;
      std::printf("guidance refused %s: %.300s", kept.c_str(), g.err.c_str());
    }
    if (c.status != 0 || g.status != 0 || simulated >= simulations || !smallSimulation(text, 2e6)) continue;
    ++simulated;
    const std::vector<std::string> simulate{cli, "simulate", scenario.string(), "--out", (work / "sim.csv").string(),
                                            "--summary", (work / "summary.json").string()};
    expectClean(text, simulate, run(simulate, work, timeout_s));
  }
  std::printf("cli_fuzz: %zu mutants, %zu accepted by check, %zu guided, %zu simulated, %zu failure(s)\n",
              mutants, accepted, guided_ok, simulated, failures);
  return failures == 0 ? 0 : 1;
}
