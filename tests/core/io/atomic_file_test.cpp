#include "core/io/atomic_file.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>
#include <sys/stat.h>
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

TEST(AtomicFile, WritesIntoASpecialFileInsteadOfReplacingIt) {
  // /dev/null or a FIFO as the target: renaming a temporary over it would turn the device into
  // a plain file. A FIFO with a reader stands in for /dev/null here.
  const fs::path fifo = scratchDir() / "pipe";
  fs::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string received;
  std::thread reader([&] { received = slurp(fifo); });
  writeFileAtomic(fifo.string(), "through the pipe\n");
  reader.join();
  EXPECT_EQ(received, "through the pipe\n");
  struct stat st {};
  ASSERT_EQ(::stat(fifo.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));
  fs::remove(fifo);
}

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

#include "core/io/csv_writer.hpp"

namespace vizir {

TEST(CsvWriter, NumbersRoundTripExactlyAndMissingValuesAreEmpty) {
  const double values[] = {0.1, 1.0 / 3.0, -6.02214076e23, 5e-324, 535.0, 7.2921158553e-5};
  for (double x : values) {
    CsvRow row;
    row.add(x);
    EXPECT_EQ(std::strtod(row.text().c_str(), nullptr), x) << row.text();
  }
  CsvRow row;
  row.add(1.5).add(std::nan("")).add(3);
  EXPECT_EQ(row.text(), "1.5,,3");
}

}  // namespace vizir
