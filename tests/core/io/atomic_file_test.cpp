#include "core/io/atomic_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace fs = std::filesystem;

namespace vizir {
namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

fs::path scratchDir() {
  fs::path d = fs::temp_directory_path() / ("vizir_atomic_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

}  // namespace

TEST(AtomicFile, WritesWholeContent) {
  const fs::path p = scratchDir() / "a.txt";
  writeFileAtomic(p.string(), "hello\n");
  EXPECT_EQ(slurp(p), "hello\n");
}

TEST(AtomicFile, UncommittedOutputLeavesOldFileAndNoTemporary) {
  const fs::path d = scratchDir() / "uncommitted";
  fs::create_directories(d);
  const fs::path p = d / "b.csv";
  writeFileAtomic(p.string(), "old");
  {
    AtomicOutputFile f(p.string());
    f.stream() << "half written";
  }  // no commit: as if an error was thrown
  EXPECT_EQ(slurp(p), "old");
  int n = 0;
  for (auto& e : fs::directory_iterator(d)) (void)e, ++n;
  EXPECT_EQ(n, 1);
}

TEST(AtomicFile, UnwritableDirectoryThrowsNamingPath) {
  try {
    writeFileAtomic("/nonexistent_dir_vizir/x.csv", "x");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent_dir_vizir/x.csv"), std::string::npos);
  }
}

}  // namespace vizir
