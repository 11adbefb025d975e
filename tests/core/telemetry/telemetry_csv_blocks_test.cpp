// core/telemetry/telemetry_csv read in blocks of whole lines on several threads
// (line_blocks.hpp): every block size from one byte up and 1, 2 or 3 threads give the same
// samples, at the line numbers the test wrote them on, as one block read on one thread; the
// blocks' texts are the file's data lines, each once; a bad row is reported at its file:line
// in whichever block it falls, and the first of two bad rows is the one reported.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/telemetry/line_blocks.hpp"
#include "core/telemetry/telemetry_csv.hpp"
#include "core/time/utc_time.hpp"
#include "telemetry_test_support.hpp"

namespace vizir {
namespace {

using test::errorOf;
using test::tempFile;

const size_t kBlockSizes[] = {1, 2, 3, 7, 13, 64, 100, 1000};

/// A CSV of `rows` rows with what a reader must get right across block edges: blank lines,
/// CRLF endings, quoted fields, rows without the attitude block, no final newline. `lines`:
/// the line number of each data row, as written.
std::string mixedCsv(int rows, std::vector<int>& lines) {
  std::string text = "t_s,r_eci_x_m,r_eci_y_m,r_eci_z_m,q_body_from_eci_w,q_body_from_eci_x,"
                     "q_body_from_eci_y,q_body_from_eci_z\n";
  int line = 1;
  for (int k = 0; k < rows; ++k) {
    if (k % 7 == 3) text += (k % 2 ? "\n" : "  \t\r\n"), ++line;  // blank lines are counted
    const std::string t = std::to_string(0.5 * k + 1.0 / 3.0);
    const std::string r = std::to_string(7e6 + k) + "," + std::to_string(-k) + ",\"" + std::to_string(3 * k) + "\"";
    const std::string q = k % 5 == 2 ? ",,," : "0.5,-0.5,0.5," + std::to_string(0.01 * k);
    text += t + "," + r + "," + q + (k % 3 == 1 ? "\r\n" : "\n");
    lines.push_back(++line);
  }
  text.pop_back();  // no newline after the last row
  if (text.back() == '\r') text.pop_back();
  return text;
}

void expectSameSamples(const Telemetry& a, const Telemetry& b, const std::string& what) {
  ASSERT_EQ(a.samples.size(), b.samples.size()) << what;
  for (size_t i = 0; i < a.samples.size(); ++i) {
    const TelemetrySample &x = a.samples[i], &y = b.samples[i];
    ASSERT_EQ(x.line, y.line) << what << " sample " << i;
    ASSERT_EQ(x.t_s, y.t_s) << what << " sample " << i;
    ASSERT_EQ(x.has_position, y.has_position) << what << " sample " << i;
    ASSERT_EQ(x.has_attitude, y.has_attitude) << what << " sample " << i;
    ASSERT_EQ(x.r_eci_m, y.r_eci_m) << what << " sample " << i;
    ASSERT_EQ(x.q_body_from_eci.coeffs(), y.q_body_from_eci.coeffs()) << what << " sample " << i;
  }
}

TEST(TelemetryCsvBlocks, EveryBlockSizeAndThreadCountReadsTheSameSamples) {
  std::vector<int> lines;
  const std::string path = tempFile("blocks.csv", mixedCsv(60, lines));
  const Telemetry one = readTelemetryCsv(path, std::nullopt, CsvReading{1, size_t{1} << 30});
  ASSERT_EQ(one.samples.size(), lines.size());
  for (size_t i = 0; i < lines.size(); ++i) {
    EXPECT_EQ(one.samples[i].line, lines[i]) << i;
    EXPECT_EQ(one.samples[i].t_s, std::stod(std::to_string(0.5 * double(i) + 1.0 / 3.0))) << i;
    EXPECT_EQ(one.samples[i].r_eci_m.z(), 3.0 * double(i)) << "the quoted field, row " << i;
    EXPECT_EQ(one.samples[i].has_attitude, i % 5 != 2) << i;
  }
  for (int threads : {1, 2, 3})
    for (size_t bytes : kBlockSizes)
      expectSameSamples(one, readTelemetryCsv(path, std::nullopt, CsvReading{threads, bytes}),
                        std::to_string(threads) + " thread(s), blocks of " + std::to_string(bytes) + " bytes");
}

TEST(TelemetryCsvBlocks, BlocksHoldEveryDataLineOnce) {
  std::vector<int> lines;
  const std::string text = mixedCsv(25, lines);
  const std::string path = tempFile("block_text.csv", text);
  const size_t offset = text.find('\n') + 1;
  for (size_t bytes : kBlockSizes) {
    std::string joined;
    for (size_t i = 0; offset + i * bytes < text.size(); ++i) {
      const std::string block = lineBlockText(path, text.size(), offset, bytes, i);
      if (!block.empty() && !joined.empty()) {  // whole lines: it starts after a newline
        EXPECT_EQ(joined.back(), '\n') << "blocks of " << bytes << " bytes, block " << i;
      }
      joined += block;
    }
    EXPECT_EQ(joined, text.substr(offset)) << "blocks of " << bytes << " bytes";
  }
}

TEST(TelemetryCsvBlocks, ABadRowIsReportedAtItsLineInAnyBlock) {
  std::vector<int> lines;
  std::string text = mixedCsv(40, lines);
  // Row 23 (at lines[23]) gets a bad number, row 31 a missing field: the first is reported.
  auto lineStart = [&](int line) {
    size_t p = 0;
    for (int n = 1; n < line; ++n) p = text.find('\n', p) + 1;
    return p;
  };
  text.insert(lineStart(lines[31]), "1,2\n");  // shifts nothing before it
  const size_t bad = lineStart(lines[23]) + text.substr(lineStart(lines[23])).find(',') + 1;
  text.insert(bad, "x");
  const std::string path = tempFile("bad_row.csv", text);
  const std::string want = "bad_row.csv:" + std::to_string(lines[23]) + ": column r_eci_x_m: 'x";
  for (int threads : {1, 2, 3})
    for (size_t bytes : kBlockSizes) {
      const std::string e = errorOf([&] { readTelemetryCsv(path, std::nullopt, CsvReading{threads, bytes}); });
      EXPECT_NE(e.find(want), std::string::npos) << threads << " thread(s), " << bytes << " bytes: " << e;
    }
  // Without the first bad row, the second: "2 fields" at its own line.
  text.erase(bad, 1);
  const std::string path2 = tempFile("bad_row2.csv", text);
  for (size_t bytes : kBlockSizes) {
    const std::string e = errorOf([&] { readTelemetryCsv(path2, std::nullopt, CsvReading{2, bytes}); });
    EXPECT_NE(e.find("bad_row2.csv:" + std::to_string(lines[31]) + ": 2 fields, the header has 8"), std::string::npos)
        << bytes << " bytes: " << e;
  }
}

TEST(TelemetryCsvBlocks, UtcTimesWithoutAnEpochStartAtTheFirstRow) {
  const std::string text =
      "time_utc,r_eci_x_m,r_eci_y_m,r_eci_z_m\n\n"
      "2026-03-20T10:00:00Z,1,2,3\n2026-03-20T10:00:01.5Z,1,2,3\n2026-03-20T10:01:00Z,1,2,3\n";
  const std::string path = tempFile("utc.csv", text);
  for (size_t bytes : kBlockSizes) {
    const Telemetry tm = readTelemetryCsv(path, std::nullopt, CsvReading{2, bytes});
    ASSERT_TRUE(tm.epoch_utc) << bytes;
    EXPECT_EQ(formatUtcIso8601(*tm.epoch_utc), formatUtcIso8601(*utcToJulianDate(*parseUtcIso8601("2026-03-20T10:00:00Z"))));
    ASSERT_EQ(tm.samples.size(), 3u) << bytes;
    EXPECT_EQ(tm.samples[0].t_s, 0.0);
    EXPECT_NEAR(tm.samples[1].t_s, 1.5, 1e-6);
    EXPECT_NEAR(tm.samples[2].t_s, 60.0, 1e-6);
    EXPECT_EQ(tm.samples[2].line, 5);
  }
  const std::string bad = tempFile("utc_bad.csv", "time_utc,r_eci_x_m,r_eci_y_m,r_eci_z_m\n\nnoon,1,2,3\n2026-03-20T10:00:01Z,1,2,3\n");
  for (size_t bytes : kBlockSizes)
    EXPECT_NE(errorOf([&] { readTelemetryCsv(bad, std::nullopt, CsvReading{2, bytes}); })
                  .find("utc_bad.csv:3: column time_utc: 'noon' is not a valid UTC time"),
              std::string::npos)
        << bytes;
}

}  // namespace
}  // namespace vizir
