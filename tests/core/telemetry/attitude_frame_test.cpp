// An AEM's body frame (attitude_frame.hpp): our guidance AEM (INSTRUMENT_1 = the camera) read
// back beside a mission whose camera is mounted 10 deg about camera X gives the plan's BODY
// attitude; without the mount, or with a frame we do not know, it is refused with the file, the
// line and the keyword; SC_BODY_n files read exactly as before.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <functional>

#include "core/earth/constants.hpp"
#include "core/io/csv_writer.hpp"
#include "core/mission/mission_json.hpp"
#include "core/simulation/plan_reference.hpp"
#include "core/telemetry/aem.hpp"
#include "core/telemetry/attitude_frame.hpp"
#include "core/telemetry/oem.hpp"
#include "core/telemetry/replay.hpp"
#include "core/time/time_scales.hpp"
#include "core/util/errors.hpp"
#include "tests/core/telemetry/telemetry_test_support.hpp"

namespace vizir {
namespace {

std::string source(const std::string& rel) { return std::string(VIZIR_SOURCE_DIR) + "/" + rel; }

using test::errorOf;
using test::tempFile;

double angleBetween(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return a.normalized().angularDistance(b.normalized());
}

/// 1-based line of the first line of `text` starting with `prefix`.
int lineOf(const std::string& text, const std::string& prefix) {
  int n = 1;
  for (size_t at = 0; at < text.size(); ++n) {
    if (text.compare(at, prefix.size(), prefix) == 0) return n;
    const size_t nl = text.find('\n', at);
    if (nl == std::string::npos) break;
    at = nl + 1;
  }
  return 0;
}

struct MountedPlan {
  Mission mission = loadMission(source("tests/data/valid/mounted_camera.json"));
  std::shared_ptr<const GuidancePlan> plan = GuidancePlan::compute(mission);
  Eigen::Quaterniond mount = cameraFromBody(mission.camera);
  JulianDate2 epoch = *utcToJulianDate(*parseUtcIso8601(mission.epoch_utc));
  /// What `vizir-cli guidance --format aem --step 1` writes (cmd_guidance.cpp).
  std::string aem() const {
    std::vector<std::vector<AemAttitude>> segments;
    for (const RouteGuidance& route : plan->routes()) {
      segments.emplace_back();
      for (double t : outputTimes(route.t0_s, route.t1_s, 1.0))
        segments.back().push_back({t, plan->sample(route, t).q_cam_from_eci});
    }
    return aemText(segments, epoch, "VIZIR", "INSTRUMENT_1", "the camera");
  }
  CcsdsReadOptions options() const {
    CcsdsReadOptions o;
    o.epoch_utc = epoch;
    return o;
  }
};

const MountedPlan& mounted() {
  static const MountedPlan m;
  return m;
}

TEST(AemFrame, GuidanceAemReadsBackAsTheBodyThroughTheMount) {
  const MountedPlan& m = mounted();
  ASSERT_NEAR(angleBetween(m.mount, Eigen::Quaterniond::Identity()), 10.0 * kPi / 180.0, 1e-12);
  const Telemetry raw = readAem(tempFile("mounted.aem", m.aem()), m.options());
  ASSERT_EQ(raw.attitude_frames.size(), m.plan->routes().size());  // one per segment
  EXPECT_EQ(raw.attitude_frames[0].name, "INSTRUMENT_1");
  EXPECT_EQ(raw.attitude_frames[0].keyword, "REF_FRAME_B");
  const Telemetry body = attitudeToBody(raw, m.mount);
  EXPECT_TRUE(body.attitude_frames.empty());
  std::vector<std::pair<const RouteGuidance*, double>> written;  // as aem() writes them
  for (const RouteGuidance& route : m.plan->routes())
    for (double t : outputTimes(route.t0_s, route.t1_s, 1.0)) written.emplace_back(&route, t);
  ASSERT_EQ(written.size(), raw.samples.size());
  ASSERT_EQ(body.samples.size(), raw.samples.size());
  double worst = 0.0, unconverted = 1e9;
  for (size_t k = 0; k < body.samples.size(); ++k) {
    const TelemetrySample& s = body.samples[k];
    EXPECT_EQ(s.attitude_frame, -1);
    // At the written time (the text keeps ns; read back, t_s is within 1e-6 s of it).
    const GuidanceSample g = m.plan->sample(*written[k].first, written[k].second);
    EXPECT_NEAR(s.t_s, written[k].second, 1e-6);
    const Eigen::Quaterniond expected = m.mount.conjugate() * g.q_cam_from_eci;
    const double sign = s.q_body_from_eci.coeffs().dot(expected.coeffs()) < 0.0 ? -1.0 : 1.0;
    worst = std::max(worst, (sign * s.q_body_from_eci.coeffs() - expected.coeffs()).cwiseAbs().maxCoeff());
    unconverted = std::min(unconverted, angleBetween(raw.samples[k].q_body_from_eci, expected));
  }
  std::printf("AEM INSTRUMENT_1 -> body over %zu samples: max |dq| %.3g; as read (camera) %.6f deg from the body\n",
              body.samples.size(), worst, unconverted * 180.0 / kPi);
  EXPECT_LT(worst, 1e-12);
  EXPECT_NEAR(unconverted, 10.0 * kPi / 180.0, 1e-9);  // read as the body, it would be off by the mount
}

TEST(AemFrame, ReplayOfTheConvertedAemFollowsThePlansBodyAttitude) {
  const MountedPlan& m = mounted();
  const std::string dir = ::testing::TempDir();
  std::vector<OemState> states;
  for (const RouteGuidance& route : m.plan->routes())
    for (double t : outputTimes(route.t0_s, route.t1_s, 1.0))
      if (states.empty() || t > states.back().t_s) states.push_back({t, m.plan->sample(route, t).eci});
  const Telemetry tm = mergeTelemetry(readOem(tempFile("mounted.oem", oemText(states, m.epoch, "VIZIR")), m.options()),
                                      readAem(tempFile("mounted2.aem", m.aem()), m.options()));
  EXPECT_NE(errorOf([&] { TelemetryReplay::build(tm); }).find("REF_FRAME_B = INSTRUMENT_1 is the camera"),
            std::string::npos);  // never replayed as the body unconverted
  const TelemetryReplay rp = TelemetryReplay::build(attitudeToBody(tm, m.mount));
  double worst = 0.0;
  for (const RouteGuidance& route : m.plan->routes()) {
    for (double t = route.t0_s + 0.25; t < route.t1_s; t += 0.5) {
      const ReplaySample s = rp.at(t);
      ASSERT_TRUE(s.has_attitude) << t;
      const Eigen::Quaterniond plan_body = m.mount.conjugate() * m.plan->sample(route, t).q_cam_from_eci;
      worst = std::max(worst, angleBetween(s.attitude.q_body_from_eci, plan_body));
    }
  }
  std::printf("replay of the converted AEM vs the plan's body attitude (mid-samples): max %.3g arcsec\n",
              worst * 180.0 / kPi * 3600.0);
  EXPECT_LT(worst * 180.0 / kPi * 3600.0, 2.0);  // smoothing + spline between 1 s samples
}

TEST(AemFrame, CameraFrameWithoutAScenarioIsRefusedSayingWhy) {
  const MountedPlan& m = mounted();
  const std::string text = m.aem();
  const Telemetry raw = readAem(tempFile("nomount.aem", text), m.options());
  const std::string e = errorOf([&] { attitudeToBody(raw, std::nullopt, "give --scenario S"); });
  const std::string where = "nomount.aem:" + std::to_string(lineOf(text, "REF_FRAME_B")) + ": REF_FRAME_B = INSTRUMENT_1";
  EXPECT_NE(e.find(where), std::string::npos) << e;
  EXPECT_NE(e.find("camera.mount_quat_cam_from_body; give --scenario S"), std::string::npos) << e;
}

TEST(AemFrame, OtherBodyFramesAreRefusedNamingLineAndKeyword) {
  const MountedPlan& m = mounted();
  for (const char* frame : {"STAR_TRACKER_1", "INSTRUMENT_2", "SENSOR_1", "GYRO_3"}) {
    std::string text = m.aem();
    const size_t at = text.find("REF_FRAME_B = INSTRUMENT_1");
    text.replace(at, 26, std::string("REF_FRAME_B = ") + frame);
    const Telemetry raw = readAem(tempFile("other.aem", text), m.options());
    const std::string e = errorOf([&] { attitudeToBody(raw, m.mount); });
    const std::string where = "other.aem:" + std::to_string(lineOf(text, "REF_FRAME_B")) + ": REF_FRAME_B = " + frame +
                              ": unsupported attitude frame (supported: SC_BODY_n";
    EXPECT_NE(e.find(where), std::string::npos) << e;
    EXPECT_NE(errorOf([&] { TelemetryReplay::build(raw); }).find(where), std::string::npos);
  }
}

TEST(AemFrame, BodyInRefFrameANamesRefFrameA) {
  VIZIR_REQUIRE_SHARED_CCSDS();
  // AEMExample04's frames swapped: REF_FRAME_A the tracker, REF_FRAME_B the inertial frame.
  std::ifstream in(test::sharedCcsds("AEMExample04.txt"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t a = text.find("REF_FRAME_A"), b = text.find("REF_FRAME_B");
  ASSERT_NE(a, std::string::npos);
  ASSERT_NE(b, std::string::npos);
  const std::string a_line = text.substr(a, text.find('\n', a) - a), b_line = text.substr(b, text.find('\n', b) - b);
  std::string swapped = text;
  swapped.replace(b, b_line.size(), "REF_FRAME_B = " + a_line.substr(a_line.find('=') + 2));
  swapped.replace(a, a_line.size(), "REF_FRAME_A = STAR_TRACKER_2");
  const Telemetry raw = readAem(tempFile("swapped.aem", swapped));
  const std::string e = errorOf([&] { attitudeToBody(raw, Eigen::Quaterniond::Identity()); });
  EXPECT_NE(e.find("swapped.aem:" + std::to_string(lineOf(swapped, "REF_FRAME_A")) + ": REF_FRAME_A = STAR_TRACKER_2"),
            std::string::npos) << e;
}

TEST(AemFrame, ScBodyFilesAreTheBodyAsRead) {
  VIZIR_REQUIRE_SHARED_CCSDS();
  for (const char* f : {"AEMExample04.txt"}) {
    const Telemetry raw = readAem(test::sharedCcsds(f));
    ASSERT_FALSE(raw.attitude_frames.empty());
    EXPECT_EQ(attitudeFrameKind(raw.attitude_frames[0].name), AttitudeFrameKind::Body) << raw.attitude_frames[0].name;
    for (const std::optional<Eigen::Quaterniond>& mount :
         {std::optional<Eigen::Quaterniond>{}, std::optional<Eigen::Quaterniond>{mounted().mount}}) {
      const Telemetry body = attitudeToBody(raw, mount);
      ASSERT_EQ(body.samples.size(), raw.samples.size());
      for (size_t k = 0; k < raw.samples.size(); ++k)
        EXPECT_EQ(body.samples[k].q_body_from_eci.coeffs(), raw.samples[k].q_body_from_eci.coeffs());
    }
    EXPECT_NO_THROW(TelemetryReplay::build(raw));  // no conversion needed
  }
}

TEST(AemFrame, MergingKeepsEachFilesFrames) {
  VIZIR_REQUIRE_SHARED_CCSDS();
  // A camera AEM merged after a body AEM: only the camera samples go through the mount.
  const MountedPlan& m = mounted();
  const Telemetry sc = readAem(test::sharedCcsds("AEMExample04.txt"));
  const Telemetry cam = readAem(tempFile("merge.aem", m.aem()), m.options());
  const Telemetry both = attitudeToBody(mergeTelemetry(sc, cam), m.mount);
  ASSERT_EQ(both.samples.size(), sc.samples.size() + cam.samples.size());
  EXPECT_EQ(both.samples[0].q_body_from_eci.coeffs(), sc.samples[0].q_body_from_eci.coeffs());
  const Eigen::Quaterniond expected = m.mount.conjugate() * cam.samples[0].q_body_from_eci;
  EXPECT_LT(angleBetween(both.samples[sc.samples.size()].q_body_from_eci, expected), 1e-15);
}

TEST(AemFrame, FrameKinds) {
  EXPECT_EQ(attitudeFrameKind("SC_BODY_1"), AttitudeFrameKind::Body);
  EXPECT_EQ(attitudeFrameKind("sc_body_2"), AttitudeFrameKind::Body);
  EXPECT_EQ(attitudeFrameKind("INSTRUMENT_1"), AttitudeFrameKind::Camera);
  EXPECT_EQ(attitudeFrameKind("INSTRUMENT_10"), AttitudeFrameKind::Unsupported);
  EXPECT_EQ(attitudeFrameKind("STAR_TRACKER_1"), AttitudeFrameKind::Unsupported);
}

}  // namespace
}  // namespace vizir
