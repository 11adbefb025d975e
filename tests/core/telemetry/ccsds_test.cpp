// CCSDS OEM / AEM readers on the Orekit test files (../shared/data/ccsds, Apache-2.0, SOURCE.md),
// time systems, frames, refusals with line numbers, and our writers' round trips.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "core/frames/celestial_frames.hpp"
#include "core/frames/earth_rotation.hpp"
#include "core/frames/eci_ecef.hpp"
#include "core/telemetry/aem.hpp"
#include "core/telemetry/oem.hpp"
#include "core/telemetry/telemetry_csv.hpp"
#include "core/time/time_scales.hpp"
#include "core/util/errors.hpp"
#include "tests/core/telemetry/telemetry_test_support.hpp"

namespace vizir {
namespace {

std::string data(const std::string& name) { return test::sharedCcsds(name); }

using test::diagnosticOf;
using test::errorOf;
using test::expectAt;
using test::tempFile;

TEST(CcsdsOem, IssFileLoadsWithItsEpochsAndStates) {
  VIZIR_REQUIRE_SHARED_CCSDS();
  const Telemetry tm = readOem(data("ISS.resampled.truncated.txt"));
  ASSERT_EQ(tm.samples.size(), 25u);
  ASSERT_TRUE(tm.epoch_utc);
  EXPECT_EQ(formatUtcIso8601(*tm.epoch_utc), "2022-01-17T12:00:00.000000Z");
  EXPECT_NEAR(tm.samples.front().t_s, 0.0, 1e-6);
  EXPECT_NEAR(tm.samples.back().t_s, 86400.0, 1e-6);  // 2022-01-18T12:00:00, no leap second
  // EME2000, so in GCRF through the frame bias: the file's values come back through it.
  const Eigen::Matrix3d B = R_frame_from_gcrf(CelestialFrame::Eme2000, JulianDate2{2451545.0, 0.0}, JulianDate2{});
  const Eigen::Vector3d r0 = B * tm.samples.front().r_eci_m, v0 = B * tm.samples.front().v_eci_m_s;
  const Eigen::Vector3d r1 = B * tm.samples.back().r_eci_m, v1 = B * tm.samples.back().v_eci_m_s;
  // First line: 545.284043961596 4217.457419990610 5288.809933277320 -7.63639664838008 ...
  EXPECT_NEAR(r0.x(), 545284.043961596, 1e-8);
  EXPECT_NEAR(r0.z(), 5288809.933277320, 1e-8);
  EXPECT_NEAR(v0.x(), -7636.39664838008, 1e-11);
  // Last line: -686.092044989599 -4188.202787453680 -5317.900983066790 7.60432652821943 ...
  EXPECT_NEAR(r1.y(), -4188202.787453680, 1e-8);
  EXPECT_NEAR(v1.x(), 7604.32652821943, 1e-11);
  EXPECT_GT((tm.samples.front().r_eci_m - r0).norm(), 0.3);  // the bias moved it (0.79 m at most)
  EXPECT_EQ(tm.samples.front().line, 40);
}

TEST(CcsdsOem, OrekitGcrfFileLoads) {
  VIZIR_REQUIRE_SHARED_CCSDS();
  const Telemetry tm = readOem(data("OEMExample5.txt"));
  ASSERT_EQ(tm.samples.size(), 49u);
  EXPECT_NEAR(tm.samples[1].t_s, 1800.0, 1e-6);
}

TEST(Ccsds, MarsCentredFilesAreRefusedAtTheirCentreLine) {
  VIZIR_REQUIRE_SHARED_CCSDS();
  expectAt(diagnosticOf([] { readOem(data("OEMExample1.txt")); }), "OEMExample1.txt", 10, "CENTER_NAME",
           DiagnosticCode::UnknownName);
  expectAt(diagnosticOf([] { readOem(data("OEM-ephemeris-number-format-error.txt")); }),
           "OEM-ephemeris-number-format-error.txt", 9, "CENTER_NAME", DiagnosticCode::UnknownName);
  for (const char* f : {"AEMExample01.txt", "AEMExample02.txt", "AEMExample10.txt", "AEM-wrong-keyword.txt"})
    EXPECT_NE(errorOf([&] { readAem(data(f)); }).find(std::string(f) + ":11: CENTER_NAME"), std::string::npos) << f;
}

TEST(Ccsds, BrokenFilesNameTheirLine) {
  VIZIR_REQUIRE_SHARED_CCSDS();
  CcsdsReadOptions o;
  o.allow_any_center = true;  // read past the centre to reach the deliberate errors
  expectAt(diagnosticOf([&] { readOem(data("OEM-ephemeris-number-format-error.txt"), o); }),
           "OEM-ephemeris-number-format-error.txt", 44, "Z", DiagnosticCode::WrongType);
  expectAt(diagnosticOf([&] { readAem(data("AEM-wrong-keyword.txt"), o); }), "AEM-wrong-keyword.txt", 24,
           "WRONG_KEYWORD", DiagnosticCode::UnknownKey);
  // The valid Mars files load when allowed: every block, all lines.
  EXPECT_EQ(readOem(data("OEMExample1.txt"), o).samples.size(), 13u);
  EXPECT_EQ(readAem(data("AEMExample01.txt"), o).samples.size(), 8u);
  EXPECT_EQ(readAem(data("AEMExample02.txt"), o).samples.size(), 4u);
  EXPECT_EQ(readAem(data("AEMExample10.txt"), o).samples.size(), 8u);
}

TEST(CcsdsAem, QuaternionOrderAndDirectionFromTheMetadata) {
  VIZIR_REQUIRE_SHARED_CCSDS();
  // AEMExample04: EARTH, EME2000 -> SC_BODY_1, A2B, QUATERNION_TYPE FIRST, QUATERNION/DERIVATIVE.
  const Telemetry tm = readAem(data("AEMExample04.txt"));
  ASSERT_EQ(tm.samples.size(), 13u);
  EXPECT_NEAR(tm.samples[12].t_s, 6.0, 1e-6);
  // conj(Q): A2B (aem.hpp), then EME2000 -> GCRF by the frame bias (celestial_frames.hpp).
  const Eigen::Quaterniond q_bias(R_frame_from_gcrf(CelestialFrame::Eme2000, JulianDate2{2451545.0, 0.0}, JulianDate2{}));
  const Eigen::Quaterniond q_file = Eigen::Quaterniond(0.488615, -0.402157, 0.581628, 0.511111).conjugate();
  const Eigen::Quaterniond& q = tm.samples[0].q_body_from_eci;
  EXPECT_LT((q.coeffs() - (q_file * q_bias).coeffs()).norm(), 1e-15);
  EXPECT_NEAR(q.angularDistance(q_file), 23.15e-3 / 206264.806, 0.05e-3 / 206264.806);  // the 23 mas bias
  // AEMExample01 has QUATERNION_TYPE LAST: "0.56748 0.03146 0.45689 0.68427" -> w = 0.68427.
  CcsdsReadOptions o;
  o.allow_any_center = true;
  const Telemetry mars = readAem(data("AEMExample01.txt"), o);
  const Eigen::Quaterniond q_mars = mars.samples[0].q_body_from_eci * q_bias.conjugate();
  EXPECT_NEAR(q_mars.w(), 0.68427, 1e-15);
  EXPECT_NEAR(q_mars.x(), -0.56748, 1e-15);
  // B2A gives the conjugate, i.e. Q itself.
  std::ifstream in(data("AEMExample04.txt"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text.replace(text.find("= A2B"), 5, "= B2A");
  const Telemetry b2a = readAem(tempFile("b2a.aem", text));
  EXPECT_NEAR((b2a.samples[0].q_body_from_eci * q_bias.conjugate()).x(), -0.402157, 1e-15);
}

std::string oneLineOem(const std::string& frame, const std::string& scale, const std::string& epoch) {
  return "CCSDS_OEM_VERS = 2.0\nCREATION_DATE = 2022-01-01T00:00:00\nORIGINATOR = TEST\nMETA_START\n"
         "OBJECT_NAME = X\nOBJECT_ID = X\nCENTER_NAME = EARTH\nREF_FRAME = " + frame +
         "\nTIME_SYSTEM = " + scale + "\nSTART_TIME = " + epoch + "\nSTOP_TIME = " + epoch +
         "\nMETA_STOP\n" + epoch + " 7000 0 0 0 7.5 0\n";
}

TEST(CcsdsOem, TimeSystemsUtcTaiTtGps) {
  CcsdsReadOptions o;
  o.epoch_utc = *utcToJulianDate(*parseUtcIso8601("2022-01-17T12:00:00"));
  // TAI - UTC = 37 s in 2022; TT = TAI + 32.184 s; GPS = TAI - 19 s.
  const auto t = [&](const std::string& scale, const std::string& epoch) {
    return readOem(tempFile("ts.oem", oneLineOem("EME2000", scale, epoch)), o).samples[0].t_s;
  };
  EXPECT_NEAR(t("UTC", "2022-01-17T12:00:00.000"), 0.0, 1e-6);
  EXPECT_NEAR(t("TAI", "2022-01-17T12:00:37.000"), 0.0, 1e-6);
  EXPECT_NEAR(t("TT", "2022-01-17T12:01:09.184"), 0.0, 1e-6);
  EXPECT_NEAR(t("GPS", "2022-01-17T12:00:18.000"), 0.0, 1e-6);
  expectAt(diagnosticOf([&] { t("TDB", "2022-01-17T12:00:00"); }), ".oem", 9, "TIME_SYSTEM", DiagnosticCode::UnknownName);
}

TEST(CcsdsOem, FramesEciItrfAndRefusals) {
  CcsdsReadOptions o;
  o.epoch_utc = *utcToJulianDate(*parseUtcIso8601("2022-01-17T12:00:00"));
  for (const char* f : {"ICRF", "GCRF"})
    EXPECT_DOUBLE_EQ(readOem(tempFile("f.oem", oneLineOem(f, "UTC", "2022-01-17T12:00:10")), o).samples[0].r_eci_m.x(), 7e6);
  // EME2000 (and its alias J2000) is not GCRF: the frame bias moves 7000 km by ~0.78 m.
  for (const char* f : {"EME2000", "J2000"}) {
    const TelemetrySample e = readOem(tempFile("f.oem", oneLineOem(f, "UTC", "2022-01-17T12:00:10")), o).samples[0];
    EXPECT_NEAR((e.r_eci_m - Eigen::Vector3d(7e6, 0, 0)).norm(), 0.751, 0.002) << f;  // along X: 0.75 of the 0.79
    EXPECT_NEAR(e.r_eci_m.norm(), 7e6, 1e-8) << f;
  }
  // ITRF: rotated into ECI with the Earth's rotation at that instant, velocity transported.
  const TelemetrySample s = readOem(tempFile("f.oem", oneLineOem("ITRF2014", "UTC", "2022-01-17T12:00:10")), o).samples[0];
  const EarthRotation earth(*o.epoch_utc);
  const StateEci e = ecefToEci(StateEcef{Eigen::Vector3d(7e6, 0, 0), Eigen::Vector3d(0, 7500, 0), Eigen::Vector3d::Zero()}, earth, 10.0);
  // The epoch arithmetic resolves the sample time to ~1e-7 s (two-part JDs near 2022), which at
  // the Earth's rotation is ~1e-5 m here (measured 9.9e-6 m).
  EXPECT_LT((s.r_eci_m - e.r_m).norm(), 1e-4);
  EXPECT_LT((s.v_eci_m_s - e.v_m_s).norm(), 1e-7);
  expectAt(diagnosticOf([&] { readOem(tempFile("f.oem", oneLineOem("CIRF", "UTC", "2022-01-17T12:00:10")), o); }),
           "f.oem", 8, "REF_FRAME", DiagnosticCode::UnknownName);
}

TEST(CcsdsAem, UnsupportedAttitudeTypeNamesLineAndKeyword) {
  VIZIR_REQUIRE_SHARED_CCSDS();
  std::ifstream in(data("AEMExample04.txt"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text.replace(text.find("QUATERNION/DERIVATIVE"), 21, "QUATERNION/SNAP");
  expectAt(diagnosticOf([&] { readAem(tempFile("eul.aem", text)); }), "eul.aem", 17, "ATTITUDE_TYPE",
           DiagnosticCode::UnknownName);
}

TEST(CcsdsWriters, OemAndAemReadBackIdentically) {
  const JulianDate2 epoch = *utcToJulianDate(*parseUtcIso8601("2026-03-20T10:00:00Z"));
  std::vector<OemState> states;
  std::vector<AemAttitude> att;
  for (int k = 0; k < 20; ++k) {
    const double t = 535.0 + 0.37 * k;
    StateEci s;
    s.r_m = Eigen::Vector3d(6.9e6 + 1.234567891 * k, -1.1e6 * std::sin(k), 3e5 / (k + 1.0));
    s.v_m_s = Eigen::Vector3d(-7512.3456789 + k, 0.123456789 * k, 1e3 * std::cos(k));
    states.push_back({t, s});
    att.push_back({t, Eigen::Quaterniond(1.0, 0.1 * k, -0.3, 0.05 * k * k).normalized()});
  }
  CcsdsReadOptions o;
  o.epoch_utc = epoch;
  const Telemetry oem = readOem(tempFile("rt.oem", oemText(states, epoch, "VIZIR")), o);
  const Telemetry aem = readAem(tempFile("rt.aem", aemText({att}, epoch, "VIZIR", "SC_BODY_1", "test")), o);
  ASSERT_EQ(oem.samples.size(), states.size());
  ASSERT_EQ(aem.samples.size(), att.size());
  for (size_t k = 0; k < states.size(); ++k) {
    EXPECT_NEAR(oem.samples[k].t_s, states[k].t_s, 1e-6);  // ns text, JD2 resolution ~0.2 us
    EXPECT_LT((oem.samples[k].r_eci_m - states[k].state.r_m).norm(), 1e-8);
    EXPECT_LT((oem.samples[k].v_eci_m_s - states[k].state.v_m_s).norm(), 1e-11);
    EXPECT_NEAR(aem.samples[k].t_s, att[k].t_s, 1e-6);
    EXPECT_EQ(aem.samples[k].q_body_from_eci.coeffs(), att[k].q_frame_from_eci.coeffs());
  }
}

TEST(TelemetryCsv, RoundTripAndErrors) {
  Telemetry tm;
  tm.epoch_utc = *utcToJulianDate(*parseUtcIso8601("2026-03-20T10:00:00Z"));
  for (int k = 0; k < 5; ++k) {
    TelemetrySample s;
    s.t_s = 0.1 * k + 1.0 / 3.0;
    s.has_position = s.has_velocity = k != 2;
    s.r_eci_m = Eigen::Vector3d(7e6 / 3.0, k, -k);
    s.v_eci_m_s = Eigen::Vector3d(1.0 / 7.0, 2, 3);
    s.has_attitude = k != 3;
    s.q_body_from_eci = Eigen::Quaterniond(0.5, -0.5, 0.5, 0.1 * k).normalized();
    tm.samples.push_back(s);
  }
  const Telemetry back = readTelemetryCsv(tempFile("rt.csv", telemetryCsvText(tm)), tm.epoch_utc);
  ASSERT_EQ(back.samples.size(), 5u);
  for (size_t k = 0; k < 5; ++k) {
    EXPECT_EQ(back.samples[k].t_s, tm.samples[k].t_s);
    EXPECT_EQ(back.samples[k].has_position, tm.samples[k].has_position);
    EXPECT_EQ(back.samples[k].has_attitude, tm.samples[k].has_attitude);
    if (tm.samples[k].has_position) {
      EXPECT_EQ(back.samples[k].r_eci_m, tm.samples[k].r_eci_m);
    }
    if (tm.samples[k].has_attitude) {
      EXPECT_EQ(back.samples[k].q_body_from_eci.coeffs(), tm.samples[k].q_body_from_eci.coeffs());
    }
  }
  EXPECT_NE(errorOf([] { readTelemetryCsv(tempFile("bad.csv", "t_s,r_eci_x_m,r_eci_y_m,r_eci_z_m\n0,1,2,3\n1,1,x2,3\n")); })
                .find("bad.csv:3: column r_eci_y_m: 'x2' is not a number"), std::string::npos);
}

}  // namespace
}  // namespace vizir
