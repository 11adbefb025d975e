// Fuzz smoke test for the ordinary build (no libFuzzer): feeds the fuzz target every file under
// the given directories, then N seeded mutations of them (bit flips, truncations, byte
// insertions and deletions, JSON/CCSDS-token and number substitutions, nesting past the depth
// limit). The seed is fresh each run (printed first), or --seed S, or the environment's
// VIZIR_FUZZ_SEED: the same seed replays the same mutations on every platform.
// Usage: *_fuzz_replay [--mutations N] [--seed S] DIR_OR_FILE...
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace {

using vizir::fuzz::Rng;

const char* const kTokens[] = {
    "{", "}", "[", "]", ",", ":", "\"", "null", "true", "false", "0", "-0", "-1", "1e999",
    "-1e999", "1e308", "5e-324", "91", "360", "-180", "0.5", "1.5", "2147483648", "128",
    "\"kind\"", "\"track\"", "\"orthodromic\"", "\"curve\"", "\"area\"", "\"stereo\"",
    "\"keplerian\"", "\"sun_synchronous\"", "\"optimal\"", "\"route_following\"", "\"zero_pitch\"",
    "\"points_deg\"", "\"duration_s\"", "\"wheels\"", "\"drag\"", "\"\\u0000\"", "\"\\ud800\"",
    "[[0,0],[0,0]]", "[1,0,0]", "{}", "[]",
    // CCSDS KVN / XML and telemetry CSV
    "\n", " = ", "META_START\n", "META_STOP\n", "DATA_START\n", "DATA_STOP\n", "COVARIANCE_START\n",
    "COVARIANCE_STOP\n", "EPOCH = ", "COMMENT ", "2016-12-31T23:59:60.5", "2000-366T00:00:00", "1e-320",
    "QUATERNION_TYPE = FIRST\n", "ATTITUDE_TYPE = SPIN\n", "REF_FRAME = TOD\n", "<", ">", "</", "<![CDATA[",
    "&amp;", ",", ",,", "nan", "inf"};

std::string mutate(std::string s, Rng& rng) {
  const int steps = 1 + static_cast<int>(rng.below(4));
  for (int k = 0; k < steps; ++k) {
    const size_t pos = rng.below(s.size() + 1);
    switch (rng.below(8)) {
      case 0:  // bit flip
        if (!s.empty()) s[std::min(pos, s.size() - 1)] ^= static_cast<char>(1u << rng.below(8));
        break;
      case 1:  // truncation
        s.resize(pos);
        break;
      case 2:  // random byte insertion
        s.insert(pos, 1, static_cast<char>(rng.below(256)));
        break;
      case 3:  // deletion of a short run
        s.erase(std::min(pos, s.size()), 1 + rng.below(8));
        break;
      case 4:  // token insertion
        s.insert(pos, kTokens[rng.below(sizeof kTokens / sizeof *kTokens)]);
        break;
      case 5: {  // replace the number at or after pos by an interesting token
        const size_t b = s.find_first_of("-0123456789", pos);
        if (b == std::string::npos) break;
        const size_t e = s.find_first_not_of("-+.eE0123456789", b);
        s.replace(b, (e == std::string::npos ? s.size() : e) - b,
                  kTokens[rng.below(sizeof kTokens / sizeof *kTokens)]);
        break;
      }
      case 6: {  // nesting: 63 deep (accepted), 65 or 100000 (past the depth limit)
        const size_t depth = rng.below(2) ? 65 : (rng.below(2) ? 63 : 100000);
        s.insert(pos, std::string(depth, '[') + "0" + std::string(rng.below(2) ? depth : depth / 2, ']'));
        break;
      }
      default: {  // duplicate a chunk elsewhere
        const size_t from = rng.below(s.size() + 1), len = rng.below(64);
        s.insert(pos, s.substr(from, len));
        break;
      }
    }
  }
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  size_t mutations = 20000;
  uint64_t seed = vizir::fuzz::freshSeed();
  if (const char* env = std::getenv("VIZIR_FUZZ_SEED")) seed = std::strtoull(env, nullptr, 10);
  std::vector<std::string> inputs;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--mutations" && i + 1 < argc)
      mutations = std::strtoull(argv[++i], nullptr, 10);
    else if (a == "--seed" && i + 1 < argc)
      seed = std::strtoull(argv[++i], nullptr, 10);
    else
      inputs.push_back(a);
  }
  std::vector<std::string> corpus;
  for (const auto& in : inputs) {
    const std::filesystem::path p(in);
    if (std::filesystem::is_directory(p)) {
      std::vector<std::filesystem::path> files;
      for (const auto& e : std::filesystem::recursive_directory_iterator(p))
        if (e.is_regular_file()) files.push_back(e.path());
      std::sort(files.begin(), files.end());  // directory order is not deterministic
      for (const auto& f : files) corpus.push_back(vizir::fuzz::readWholeFile(f));
    } else if (std::filesystem::is_regular_file(p)) {
      corpus.push_back(vizir::fuzz::readWholeFile(p));
    } else {
      std::fprintf(stderr, "%s: no such file or directory: %s\n", argv[0], in.c_str());
      return 2;
    }
  }
  if (corpus.empty()) {
    std::fprintf(stderr, "%s: no input files\n", argv[0]);
    return 2;
  }
  std::printf("%s: seed %llu (VIZIR_FUZZ_SEED=%llu or --seed repeats this run)\n", argv[0],
              static_cast<unsigned long long>(seed), static_cast<unsigned long long>(seed));
  std::fflush(stdout);
  for (const auto& c : corpus)
    LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(c.data()), c.size());
  Rng rng{seed};
  for (size_t i = 0; i < mutations; ++i) {
    const std::string m = mutate(corpus[rng.below(corpus.size())], rng);
    LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(m.data()), m.size());
  }
  std::printf("%s: %zu files, %zu mutations, no failure (seed %llu)\n", argv[0], corpus.size(), mutations,
              static_cast<unsigned long long>(seed));
  return 0;
}
