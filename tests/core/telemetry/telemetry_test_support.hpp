// Small helpers shared by the telemetry tests.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>

#include "core/util/diagnostic.hpp"
#include "core/util/errors.hpp"

namespace vizir::test {

/// The diagnostic of the FileError `f` throws (a failure, and an empty one, otherwise).
inline Diagnostic diagnosticOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const FileError& e) {
    return e.diagnostic();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not a FileError: " << e.what();
    return {};
  }
  ADD_FAILURE() << "no error";
  return {};
}

/// The diagnostic names the file (its name ends so), the line, the keyword and the code.
inline void expectAt(const Diagnostic& d, const std::string& file_end, int line, const std::string& keyword,
                     DiagnosticCode code) {
  EXPECT_GE(d.file.size(), file_end.size()) << d.message();
  EXPECT_EQ(d.file.substr(d.file.size() >= file_end.size() ? d.file.size() - file_end.size() : 0), file_end)
      << d.message();
  EXPECT_EQ(d.line, line) << d.message();
  EXPECT_EQ(d.keyword, keyword) << d.message();
  EXPECT_STREQ(diagnosticId(d.code), diagnosticId(code)) << d.message();
}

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
