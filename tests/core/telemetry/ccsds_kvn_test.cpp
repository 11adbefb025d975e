// core/telemetry/ccsds_kvn's public behaviour, small: "KEY = value" lines with their file line
// numbers (blank lines skipped, keys upper-cased, COMMENT never a key), strict numbers with
// "FILE:LINE:" errors, and the frame classes of doc/formats.md §5.4.
#include <gtest/gtest.h>

#include "core/telemetry/ccsds_kvn.hpp"
#include "tests/core/telemetry/telemetry_test_support.hpp"

namespace vizir {
namespace {

TEST(CcsdsKvn, LinesKeepTheirNumbersAndKeys) {
  const std::string path = test::tempFile("kvn_lines.oem",
                                          "CCSDS_OEM_VERS = 2.0\n\n  object_name =  SAT 1 \r\n"
                                          "COMMENT a = b is no key\n2026-01-01T00:00:00 1 2 3\n");
  const std::vector<KvnLine> l = readKvnLines(path);
  ASSERT_EQ(l.size(), 4u);
  EXPECT_EQ(l[0].number, 1);
  EXPECT_EQ(l[0].key, "CCSDS_OEM_VERS");
  EXPECT_EQ(l[0].value, "2.0");
  EXPECT_EQ(l[1].number, 3);
  EXPECT_EQ(l[1].key, "OBJECT_NAME");
  EXPECT_EQ(l[1].value, "SAT 1");
  EXPECT_FALSE(l[2].keyValue());
  EXPECT_EQ(l[3].number, 5);
  EXPECT_FALSE(l[3].keyValue());
  EXPECT_EQ(splitWords(l[3].text), (std::vector<std::string>{"2026-01-01T00:00:00", "1", "2", "3"}));
  EXPECT_NE(test::errorOf([] { readKvnLines("/nonexistent/x.oem"); }).find("/nonexistent/x.oem"), std::string::npos);
}

TEST(CcsdsKvn, NumbersAreStrictAndNameTheLine) {
  EXPECT_EQ(kvnNumber("f.oem", 3, "-1.25e3"), -1250.0);
  EXPECT_EQ(test::errorOf([] { kvnNumber("f.oem", 7, "12abc"); }), "f.oem:7: '12abc' is not a number");
  EXPECT_EQ(test::errorOf([] { kvnNumber("f.oem", 8, ""); }).rfind("f.oem:8:", 0), 0u);
}

TEST(CcsdsKvn, FrameClasses) {
  // Inertial frames, TEME and TOD included (turned into GCRF through ERFA, celestial_frames.hpp).
  for (const char* eci : {"EME2000", "GCRF", "ICRF", "J2000", "eme2000", "TEME", "TOD"})
    EXPECT_EQ(classifyFrame(eci), FrameClass::Eci) << eci;
  for (const char* ecef : {"ITRF2000", "ITRF-93", "ITRF"}) EXPECT_EQ(classifyFrame(ecef), FrameClass::Ecef) << ecef;
  for (const char* body : {"SC_BODY_1", "INSTRUMENT_1", "STAR_TRACKER_2"}) EXPECT_EQ(classifyFrame(body), FrameClass::Body) << body;
  for (const char* other : {"LVLH", "RTN", ""}) EXPECT_EQ(classifyFrame(other), FrameClass::Unsupported) << other;
}

}  // namespace
}  // namespace vizir
