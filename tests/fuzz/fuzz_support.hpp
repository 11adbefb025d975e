// What the fuzz drivers share: a portable random sequence, a fresh seed, whole-file reading.
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

namespace vizir::fuzz {

/// splitmix64: the same sequence on every platform (std distributions are not portable).
struct Rng {
  uint64_t s;
  uint64_t next() {
    uint64_t z = (s += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  size_t below(size_t n) { return n == 0 ? 0 : static_cast<size_t>(next() % n); }
  bool chance(int percent) { return below(100) < static_cast<size_t>(percent); }
};

/// A seed that differs from run to run (printed by the drivers so that a run can be repeated).
inline uint64_t freshSeed() {
  return (static_cast<uint64_t>(std::random_device{}()) << 32 ^ std::random_device{}()) ^
         static_cast<uint64_t>(std::chrono::system_clock::now().time_since_epoch().count());
}

inline std::string readWholeFile(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace vizir::fuzz
