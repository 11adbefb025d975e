// CCSDS conformance on Orekit's corpus (../shared/data/ccsds/orekit-corpus): ADM v1 and
// v2 layouts, Euler and spin attitudes against the same file's quaternions, XML = KVN, exact
// epochs, covariance blocks kept and refused when broken, the right reason for each refusal.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/frames/celestial_frames.hpp"
#include "core/telemetry/aem.hpp"
#include "core/telemetry/oem.hpp"
#include "core/telemetry/telemetry_file.hpp"
#include "tests/core/telemetry/telemetry_test_support.hpp"

namespace vizir {
namespace {

using test::diagnosticOf;
using test::errorOf;
using test::tempFile;

std::string corpus(const std::string& name) { return test::sharedCcsds("orekit-corpus/" + name); }

CcsdsReadOptions anyCentre() {
  CcsdsReadOptions o;
  o.allow_any_center = true;
  return o;
}

Telemetry readAny(const std::string& path, const CcsdsReadOptions& o = {}) {
  return telemetryKind(test::readAll(path)) == "OEM" ? readOem(path, o) : readAem(path, o);
}

double angleBetween(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return a.normalized().angularDistance(b.normalized());
}

TEST(CcsdsCorpus, EveryValidFileReadsAndEveryBrokenOneNamesItsLine) {
  VIZIR_REQUIRE_SHARED_CCSDS();
  // Past the centre (allow_any_center), every valid file reads; the broken ones fail at a line.
  // AEMExample13.xml's LVLH attitude needs an orbit: refused by name (aem.hpp).
  size_t valid = 0, broken = 0;
  for (const std::string dir : {"", "earth-centred/"}) {
    for (const auto& e : std::filesystem::directory_iterator(corpus(dir))) {
      const std::string name = e.path().filename().string();
      if (!e.is_regular_file() || name == "SOURCE.md" || name.find("OEMExample7.txt.") == 0) continue;
      const bool is_broken = name.find("error") != std::string::npos || name.find("inconsistent") != std::string::npos ||
                             name.find("wrong") != std::string::npos || name.find("too-") != std::string::npos ||
                             name.find("spurious") != std::string::npos || name.find("missing") != std::string::npos ||
                             name.find("keyword-within") != std::string::npos;
      const std::string err = errorOf([&] { readAny(e.path().string(), anyCentre()); });
      if (is_broken) {
        ++broken;
        const Diagnostic d = diagnosticOf([&] { readAny(e.path().string(), anyCentre()); });
        EXPECT_EQ(std::filesystem::path(d.file).filename().string(), name) << dir << name << ": " << err;
        EXPECT_TRUE(d.line && *d.line > 0) << dir << name << ": " << err;
      } else if (name == "AEMExample13.xml") {
        const Diagnostic d = diagnosticOf([&] { readAny(e.path().string(), anyCentre()); });
        EXPECT_EQ(d.keyword, "REF_FRAME_A") << err;
        EXPECT_EQ(d.code, DiagnosticCode::UnknownName) << err;
      } else if (name == "OEMExample2.txt" || name == "OEMExample9.txt") {  // Orekit too needs the reference given
        const Diagnostic d = diagnosticOf([&] { readAny(e.path().string(), anyCentre()); });
        EXPECT_EQ(d.keyword, "TIME_SYSTEM") << err;
        EXPECT_EQ(d.code, DiagnosticCode::UnknownName) << err;
      } else {
        ++valid;
        EXPECT_EQ(err, "no error") << dir << name;
      }
    }
  }
  EXPECT_EQ(valid, 38u);   // of the corpus as SOURCE.md describes it
  EXPECT_EQ(broken, 32u);
}

TEST(CcsdsCorpus, BrokenFilesAreRefusedForTheirOwnReason) {
  VIZIR_REQUIRE_SHARED_CCSDS();
  const std::pair<const char*, const char*> cases[] = {
      {"AEM-inconsistent-direction.txt", ":14: ATTITUDE_DIR: not a keyword of ADM version 2"},
      {"AEM-inconsistent-quaternion-type.txt", "QUATERNION_TYPE = FIRST: ADM version 2 puts the scalar last"},
      {"AEM-inconsistent-rotation-sequence.txt", "EULER_ROT_SEQ = 7051995: not a rotation sequence"},
      {"AEM-inconsistent-time-systems.txt", "TIME_SYSTEM = TCG: inconsistent with the first segment's UTC"},
      {"AEM-missing-attitude-type.txt", "ATTITUDE_TYPE missing in the metadata block"},
      {"AEM-keyword-within-ephemeris.txt", "unexpected keyword among the data lines"},
      {"AEM-wrong-keyword.txt", "WRONG_KEYWORD: unknown AEM metadata keyword"},
      {"spurious-metadata.txt", ":26: META_START: DATA_START expected after the metadata block of line 5"},
      {"OEM-covariance-number-format-error.txt", "CY_Y = 'this-is-not-a-number': not a number"},
      {"OEM-too-many-covariance-columns.txt", "covariance row 1 has 6 number(s), 1 expected"},
      {"OEM-too-few-covariance-columns.txt", "number(s),"},
      {"OEM-inconsistent-time-systems.txt", "TIME_SYSTEM = TCG: inconsistent"},
      {"OEM-wrong-keyword.txt", "WRONG_KEYWORD"},
  };
  for (const auto& [name, reason] : cases) {
    const std::string err = errorOf([&] { readAny(corpus(std::string("earth-centred/") + name)); });
    EXPECT_NE(err.find(name), std::string::npos) << err;
    EXPECT_NE(err.find(reason), std::string::npos) << name << ": " << err;
  }
  for (const char* name : {"OEM-too-large-covariance-dimension.txt", "OEM-too-small-covariance-dimension.txt",
                           "OEM-keyword-within-covariance.txt"}) {
    const Diagnostic d = diagnosticOf([&] { readOem(corpus(name), anyCentre()); });
    EXPECT_EQ(std::filesystem::path(d.file).filename().string(), name) << d.message();
    // A row of the wrong length, or a keyword inside the block.
    EXPECT_TRUE(d.code == DiagnosticCode::WrongType || d.code == DiagnosticCode::UnknownKey) << d.message();
  }
}

TEST(CcsdsAdm2, QuaternionSegmentIsScalarLastAToB) {
  VIZIR_REQUIRE_SHARED_CCSDS();
  const Telemetry tm = readAem(corpus("earth-centred/AEMv2-quaternion-from-Example14.txt"));
  ASSERT_EQ(tm.samples.size(), 11u);
  EXPECT_EQ(tm.samples[10].t_s, 300.0);  // exact epochs: 2023-01-01T00:05:00.0000 TAI
  // "0.171010 -0.030154 0.336824 0.925417": QC last, EME2000 -> SC_BODY_1, q_body_from_eme = conj(Q).
  const Eigen::Quaterniond q_bias(R_frame_from_gcrf(CelestialFrame::Eme2000, JulianDate2{2451545.0, 0.0}, JulianDate2{}));
  const Eigen::Quaterniond Q(0.925417, 0.171010, -0.030154, 0.336824);
  EXPECT_LT((tm.samples[0].q_body_from_eci.coeffs() - (Q.conjugate() * q_bias).coeffs()).norm(), 1e-15);
}

TEST(CcsdsAdm2, EulerAnglesAgreeWithTheSameFilesQuaternions) {
  VIZIR_REQUIRE_SHARED_CCSDS();
  // AEMExample14 (MMS, ADM v2) gives one attitude twice: QUATERNION/ANGVEL (its 4th segment) and
  // EULER_ANGLE/ANGVEL ZXZ (its 5th) at the same ten epochs, to the 6 digits written
  // (1e-6 of a unit quaternion, 0.5e-6 deg of an angle: a few 1e-6 rad).
  const Telemetry tm = readAem(corpus("AEMExample14.txt"));
  std::vector<const TelemetrySample*> quat, euler;
  for (const TelemetrySample& s : tm.samples) {
    if (s.attitude_frame == 3) quat.push_back(&s);
    if (s.attitude_frame == 4) euler.push_back(&s);
  }
  ASSERT_EQ(quat.size(), 10u);
  ASSERT_EQ(euler.size(), 10u);
  for (size_t k = 0; k < 10; ++k) {
    EXPECT_EQ(quat[k]->t_s, euler[k]->t_s);
    EXPECT_LT(angleBetween(quat[k]->q_body_from_eci, euler[k]->q_body_from_eci), 3e-6) << k;  // measured 1.3e-6
  }
  // A 20 deg mistake in the convention (e.g. the angles' order reversed) would show.
  EXPECT_GT(angleBetween(quat[0]->q_body_from_eci, quat[1]->q_body_from_eci), 0.1);
}

TEST(CcsdsAdm1, SpinAxisIsTheBodyZAtAlphaDelta) {
  VIZIR_REQUIRE_SHARED_CCSDS();
  // AEMExample03 (ST5, SPIN, J2000): body Z in J2000 = (cos d cos a, cos d sin a, sin d).
  const Telemetry tm = readAem(corpus("AEMExample03.txt"));
  ASSERT_EQ(tm.samples.size(), 8u);
  const double a = 2.6862511e+002 * M_PI / 180, d = 6.8448486e+001 * M_PI / 180;
  const Eigen::Matrix3d R_eme = R_frame_from_gcrf(CelestialFrame::Eme2000, JulianDate2{2451545.0, 0.0}, JulianDate2{});
  const Eigen::Vector3d z_eme = R_eme * (tm.samples[0].q_body_from_eci.conjugate() * Eigen::Vector3d::UnitZ());
  EXPECT_LT((z_eme - Eigen::Vector3d(std::cos(d) * std::cos(a), std::cos(d) * std::sin(a), std::sin(d))).norm(), 1e-12);
  // Spin angle: 159.69509 -> 145.93720 deg in 0.125 s about Z (SPIN_ANGLE_VEL -109.965 deg/s).
  const double turned = angleBetween(tm.samples[0].q_body_from_eci, tm.samples[1].q_body_from_eci);
  EXPECT_NEAR(turned * 180 / M_PI, 159.69509 - 145.93720, 0.02);
}

TEST(CcsdsXml, XmlAndKvnFormsOfOneMessageReadIdentically) {
  VIZIR_REQUIRE_SHARED_CCSDS();
  const Telemetry kvn = readAem(corpus("AEMExample03.txt")), xml = readAem(corpus("AEMExample03.xml"));
  ASSERT_EQ(kvn.samples.size(), xml.samples.size());
  for (size_t k = 0; k < kvn.samples.size(); ++k) {
    EXPECT_EQ(kvn.samples[k].t_s, xml.samples[k].t_s);
    EXPECT_EQ(kvn.samples[k].q_body_from_eci.coeffs(), xml.samples[k].q_body_from_eci.coeffs());
  }
  const Telemetry okvn = readOem(corpus("OEMExample3.txt"), anyCentre()), oxml = readOem(corpus("OEMExample3.xml"), anyCentre());
  ASSERT_EQ(oxml.samples.size(), 4u);
  EXPECT_EQ(oxml.covariances.size(), 1u);
  EXPECT_EQ(oxml.samples[0].line, 30);  // <stateVector>
  // AEMExample11.xml: EULER_ANGLE/RATE, sequence 123, B = SC_BODY_1.
  const Telemetry e11 = readAem(corpus("AEMExample11.xml"));
  ASSERT_EQ(e11.samples.size(), 2u);
  const double d2r = M_PI / 180;
  const Eigen::Quaterniond q123 = Eigen::Quaterniond(Eigen::AngleAxisd(-15 * d2r, Eigen::Vector3d::UnitZ())) *
                                  Eigen::Quaterniond(Eigen::AngleAxisd(-0.9 * d2r, Eigen::Vector3d::UnitY())) *
                                  Eigen::Quaterniond(Eigen::AngleAxisd(-45 * d2r, Eigen::Vector3d::UnitX()));
  const Eigen::Quaterniond q_bias(R_frame_from_gcrf(CelestialFrame::Eme2000, JulianDate2{2451545.0, 0.0}, JulianDate2{}));
  EXPECT_LT(angleBetween(e11.samples[0].q_body_from_eci, q123 * q_bias), 1e-15);
  // A broken XML names its line.
  std::string text = test::readAll(corpus("OEMExample3.xml"));
  text.replace(text.find("<X>"), 3, "<W>");
  text.replace(text.find("</X>"), 4, "</W>");
  test::expectAt(diagnosticOf([&] { readOem(tempFile("bad.xml", text), anyCentre()); }), "bad.xml", 32, "W",
                 DiagnosticCode::UnknownKey);
  EXPECT_EQ(diagnosticOf([&] { readOem(tempFile("cut.xml", text.substr(0, 900)), anyCentre()); }).code,
            DiagnosticCode::Syntax);
}

TEST(CcsdsEpochs, SampleTimesReadBackAsWritten) {
  VIZIR_REQUIRE_SHARED_CCSDS();
  // OEMExample5: 49 states every 1800 s from 22:31:43.121856 (it was 300.0000000349).
  const Telemetry tm = readOem(test::sharedCcsds("OEMExample5.txt"));
  ASSERT_EQ(tm.samples.size(), 49u);
  for (size_t k = 0; k < tm.samples.size(); ++k) EXPECT_EQ(tm.samples[k].t_s, 1800.0 * k) << k;
  // Day-of-year and calendar forms are one instant; a leap second is a second.
  const auto doy = parseEpochExact("2006-090T05:00:00.071", TimeSystem::Utc);
  const auto cal = parseEpochExact("2006-03-31T05:00:00.071", TimeSystem::Utc);
  ASSERT_TRUE(doy && cal);
  EXPECT_EQ(secondsBetween(*doy, *cal), 0.0);
  const auto before = parseEpochExact("2016-12-31T23:59:59.25", TimeSystem::Utc);
  const auto leap = parseEpochExact("2016-12-31T23:59:60.25", TimeSystem::Utc);
  const auto after = parseEpochExact("2017-01-01T00:00:00.25", TimeSystem::Utc);
  ASSERT_TRUE(before && leap && after);
  EXPECT_EQ(secondsBetween(*before, *after), 2.0);
  EXPECT_EQ(secondsBetween(*leap, *after), 1.0);
  EXPECT_FALSE(parseEpochExact("2016-12-31T23:59:60.25", TimeSystem::Tai));
  EXPECT_FALSE(parseEpochExact("2015-12-31T23:59:60", TimeSystem::Utc));  // no leap second then
  EXPECT_FALSE(parseEpochExact("2006-366T00:00:00", TimeSystem::Utc));    // 2006 has 365 days
  // TT and GPS against TAI, exactly.
  const auto tt = parseEpochExact("2022-01-17T12:01:09.184", TimeSystem::Tt);
  const auto tai = parseEpochExact("2022-01-17T12:00:37", TimeSystem::Tai);
  const auto gps = parseEpochExact("2022-01-17T12:00:18", TimeSystem::Gps);
  ASSERT_TRUE(tt && tai && gps);
  EXPECT_NEAR(secondsBetween(*tai, *tt), 0.0, 1e-14);  // 0.184 s is not a binary fraction
  EXPECT_EQ(secondsBetween(*tai, *gps), 0.0);
  // Our writer's text reads back to the nanosecond written.
  const TaiInstant t = addSeconds(*tai, 535.37);
  EXPECT_EQ(formatCcsdsEpochUtc(t), "2022-01-17T12:08:55.370000000");
}

TEST(CcsdsCovariance, BlocksAreKeptInGcrfAndSi) {
  VIZIR_REQUIRE_SHARED_CCSDS();
  // OEMExample3 (Mars: read past the centre): an EME2000 block and an RTN block at 21:29:07.267
  // (one matrix, two frames), another EME2000 block a day later.
  const Telemetry tm = readOem(corpus("OEMExample3.txt"), anyCentre());
  ASSERT_EQ(tm.covariances.size(), 3u);
  EXPECT_EQ(tm.covariances[1].line, 80);
  const TelemetryCovariance& c = tm.covariances[0];
  // km^2 -> m^2; the bias (1e-7 rad) changes the first element by < 1e-6 relative.
  EXPECT_NEAR(c.P_eci(0, 0), 3.3313494e-04 * 1e6, 3.3313494e-04 * 1e6 * 1e-6);
  EXPECT_LT((c.P_eci - c.P_eci.transpose()).norm(), 1e-15 * c.P_eci.norm());
  // A rotation keeps the trace of the position block (RTN or EME2000 alike).
  for (const TelemetryCovariance& k : {tm.covariances[0], tm.covariances[1]}) {
    const double trace = k.P_eci.topLeftCorner<3, 3>().trace();
    EXPECT_NEAR(trace, (3.3313494e-04 + 6.7824216e-04 + 3.2319319e-04) * 1e6, 1e-9);
  }
  ASSERT_TRUE(positionSigma3_m(c));
  EXPECT_GT(*positionSigma3_m(c), 3.0 * std::sqrt(6.7824216e-04 * 1e6));  // >= the largest diagonal
  TelemetryCovariance d;
  d.P_eci.topLeftCorner<3, 3>() = Eigen::Vector3d(4.0, 9.0, 16.0).asDiagonal();
  EXPECT_DOUBLE_EQ(*positionSigma3_m(d), 12.0);
  d.P_eci(0, 0) = -4.0;
  EXPECT_FALSE(positionSigma3_m(d));  // not a covariance: no figure rather than NaN
}

TEST(CcsdsFrames, TodAndTemeStatesAreTurnedIntoGcrf) {
  VIZIR_REQUIRE_SHARED_CCSDS();
  // test.oem: ISS in TOD (Orekit's TLE translation). Its radius is kept; the frame moves it by
  // the precession since J2000 (~0.27 deg in 2019: ~30 km at 6700 km).
  const std::string path = corpus("test.oem");
  const Telemetry tod = readOem(path);
  std::string text = test::readAll(path);
  text.replace(text.find("REF_FRAME = TOD"), 15, "REF_FRAME = GCRF");
  const Telemetry raw = readOem(tempFile("as_gcrf.oem", text));
  ASSERT_EQ(tod.samples.size(), raw.samples.size());
  const double shift = (tod.samples[0].r_eci_m - raw.samples[0].r_eci_m).norm();
  EXPECT_NEAR(tod.samples[0].r_eci_m.norm(), raw.samples[0].r_eci_m.norm(), 1e-6);
  EXPECT_GT(shift, 20e3);
  EXPECT_LT(shift, 40e3);
}

}  // namespace
}  // namespace vizir
