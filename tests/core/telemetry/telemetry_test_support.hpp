// Small helpers shared by the telemetry tests.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>

#include "core/util/errors.hpp"

namespace vizir::test {

/// The InputError message `f` throws, or "no error".
inline std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

/// Writes `text` to a file of the test's temporary directory; returns its path.
inline std::string tempFile(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

/// The whole file as text ("" when it cannot be read).
inline std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

/// A file of ../shared/data/ccsds (real CCSDS files from Orekit's repository, read where they
/// are, never copied), e.g. "ISS.resampled.truncated.txt" or "orekit-corpus/AEMExample14.txt".
inline std::string sharedCcsds(const std::string& name) {
  return std::string(VIZIR_SHARED_DIR) + "/data/ccsds/" + name;
}
inline bool haveSharedCcsds() { return std::filesystem::is_directory(sharedCcsds("")); }

}  // namespace vizir::test

/// Skips the test (with the reason) when ../shared/data/ccsds is not beside the project.
#define VIZIR_REQUIRE_SHARED_CCSDS()                                                        \
  do {                                                                                      \
    if (!::vizir::test::haveSharedCcsds())                                                  \
      GTEST_SKIP() << ::vizir::test::sharedCcsds("") << " is absent (the shared test data)"; \
  } while (0)
