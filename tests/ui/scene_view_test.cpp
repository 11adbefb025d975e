// SceneView (the interactive 3D view) on the project's osmesa platform (ctest ui.scene_view_test):
// a frame of the demo with the Earth in it; two times differ where the satellite is; a real mouse
// drag turns the camera, the wheel zooms, a double-click resets; the view kind combo switches to
// the sensor view; with telemetry, two panes side by side whose overlays differ; frames are
// built off the GUI thread, and playing at x10 they keep coming for later times, then settle on
// the paused time. On Qt's offscreen platform (ctest ui.scene_view_offscreen,
// placeholderWithoutOpenGl only): no OpenGL, the placeholder text, no crash.
#include <QApplication>
#include <QComboBox>
#include <QLabel>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>
#include <algorithm>
#include <memory>
#include <vector>

#include "core/mission/mission_json.hpp"
#include "core/simulation/plan_reference.hpp"
#include "core/telemetry/synthesizer.hpp"
#include "core/time/utc_time.hpp"
#include "tests/ui/image_compare.hpp"
#include "tests/ui/ui_test_support.hpp"
#include "ui/render/scene_renderer.hpp"
#include "ui/timeline/time_source.hpp"
#include "ui/view3d/scene_view.hpp"
#include "ui/worker/mission_computation.hpp"

using namespace vizir;
using namespace vizir::ui;

namespace {

constexpr double kT_s = 565.0;  // inside the demo's first route (535 .. 615 s)

bool onOffscreen() { return QGuiApplication::platformName() == QLatin1String("offscreen"); }

/// Sets the time and waits until the frames stop coming (the first frames load textures:
/// `frames` asks for that many frames of this time).
QImage frameAt(SceneView& v, double t_s, int frames = 1) {
  QSignalSpy shown(&v, &SceneView::frameShown);
  for (int k = 0; k < frames; ++k) {
    v.setTime(t_s);
    if (!shown.wait(20000)) return {};
    while (shown.wait(150)) {}  // a frame of an older state was in flight: take the newest
  }
  return v.image();
}

/// With VIZIR_TEST_IMAGES=DIR, saves `img` as DIR/scene_view_<name>.png (to look at them).
void keep(const QImage& img, const char* name) {
  const QString dir = qEnvironmentVariable("VIZIR_TEST_IMAGES");
  if (!dir.isEmpty()) img.save(dir + QStringLiteral("/scene_view_%1.png").arg(QLatin1String(name)));
}

/// Share of pixels in `r` that are not near-black (the Earth, even its night side, not the
/// background's (2, 2, 8) between sparse stars).
double brightShare(const QImage& img, const QRect& r) {
  int n = 0, bright = 0;
  for (int y = r.top(); y <= r.bottom(); ++y)
    for (int x = r.left(); x <= r.right(); ++x, ++n) {
      const QRgb c = img.pixel(x, y);
      bright += std::max({qRed(c), qGreen(c), qBlue(c)}) > 15;
    }
  return n ? double(bright) / n : 0.0;
}

double meanAbsIn(const QImage& a, const QImage& b, const QRect& r) {
  return test::compareImages(a.copy(r), b.copy(r), 48).meanAbs;
}

/// The telemetry of the demo's first route, noise-free, as `vizir-cli synth-telemetry` makes it.
std::shared_ptr<const TelemetryReplay> demoTelemetry(const ComputeResult& r) {
  const RouteOutcome& o = r.routes.at(0);
  const Eigen::Quaterniond q_cam_from_body = cameraFromBody(r.mission.camera);
  SynthOptions opt;
  opt.t0_s = o.guidance->t0_s;
  opt.t1_s = o.guidance->t1_s;
  opt.noise_position_m = opt.noise_velocity_m_s = opt.noise_attitude_arcsec = 0.0;
  auto truth = [&](double t) {
    TruthSample x;
    const StateEci s = o.plan->environment().ephemeris().stateAt(t);
    x.r_v_eci = std::make_pair(s.r_m, s.v_m_s);
    x.q_body_from_eci = q_cam_from_body.conjugate() * o.plan->sample(*o.guidance, t).q_cam_from_eci;
    return x;
  };
  const auto epoch = utcToJulianDate(*parseUtcIso8601(r.mission.epoch_utc));
  return std::make_shared<const TelemetryReplay>(
      TelemetryReplay::build(synthesizeTelemetry(truth, opt, epoch)));
}

}  // namespace

class SceneViewTest : public QObject {
  Q_OBJECT
  QTemporaryDir tmp_;
  ComputeResultPtr demo_;

  void makeView(SceneView& v, QSize size = {480, 300}) {
    v.resize(size);
    v.show();
    QVERIFY(QTest::qWaitForWindowExposed(&v));
    QVERIFY2(v.openGlAvailable(), "this test runs on the osmesa platform (ctest sets it)");
    v.setResult(demo_);
  }

  QRect paneRect(const SceneView& v) const {
    return QRect(0, 0, v.width(), v.height() - v.barHeight());
  }

 private slots:
  void initTestCase() {
    test::isolateSettings(tmp_);
    demo_ = test::computeDemo();
    QVERIFY(demo_->errors.empty());
    QVERIFY(demo_->routes.at(0).simulation);
  }

  void drawsTheEarth() {
    if (onOffscreen()) QSKIP("needs OpenGL (the osmesa ctest)");
    SceneView v;
    makeView(v);
    const QImage img = frameAt(v, kT_s, 3);
    QVERIFY(!img.isNull());
    keep(img, "orbit");
    QCOMPARE(img.size(), paneRect(v).size());
    QCOMPARE(v.time_s(), kT_s);
    QVERIFY(v.error().isEmpty());
    // The orbit view at 22 000 km: the Earth fills the middle of the picture.
    const QRect centre(img.width() / 2 - 40, img.height() / 2 - 40, 80, 80);
    const double earth = brightShare(img, centre), corner = brightShare(img, {0, img.height() - 30, 30, 30});
    qInfo("bright share: centre %.3f, bottom-left corner %.3f", earth, corner);
    QVERIFY(earth > 0.9);
    QVERIFY(corner < 0.2);
    // The widget shows it below the control bar.
    const QImage shown = v.grab().toImage().convertToFormat(QImage::Format_RGB32);
    QVERIFY(test::compareImages(shown.copy(0, v.barHeight(), img.width(), img.height()),
                                img.convertToFormat(QImage::Format_RGB32), 48).meanAbs < 2.0);
  }

  void twoTimesDifferWhereTheSatelliteIs() {
    if (onOffscreen()) QSKIP("needs OpenGL (the osmesa ctest)");
    SceneView v;
    makeView(v);
    // 565 s: guided on route 0; 625 s: the nadir attitude after it (the satellite model turns).
    const QImage a = frameAt(v, kT_s, 3), b = frameAt(v, 625.0);
    QVERIFY(!a.isNull() && !b.isNull());
    QCOMPARE(a.size(), b.size());
    keep(b, "orbit_625");
    const auto source = SceneSource::make(demo_);
    QRect boxes[2];
    for (int k = 0; k < 2; ++k) {
      const render::SceneState s = source->frameAt(k ? 625.0 : kT_s, render::SceneDrive::Guidance, nullptr).main;
      const auto px = render::cameraFor(v.viewSettings(), s).project(s.sat_r_eci_m, a.width(), a.height());
      QVERIFY(px);
      boxes[k] = QRect(int(px->x()) - 15, int(px->y()) - 15, 31, 31);
    }
    const QRect sat = boxes[0].united(boxes[1]).intersected(a.rect());
    const double there = meanAbsIn(a, b, sat);
    const QRect far(0, a.height() - 60, 60, 60);  // a corner: stars only
    const double elsewhere = test::compareImages(a, b, 48).meanAbs, corner = meanAbsIn(a, b, far);
    qInfo("mean |difference| around the satellite %.2f, whole image %.2f, corner %.2f", there,
          elsewhere, corner);
    QVERIFY(there > 10.0);
    QVERIFY(there > 3.0 * elsewhere);
    QVERIFY(corner < 1.0);
  }

  void mouseTurnsZoomsAndResets() {
    if (onOffscreen()) QSKIP("needs OpenGL (the osmesa ctest)");
    SceneView v;
    makeView(v);
    const QImage before = frameAt(v, kT_s, 3);
    const ViewSpec v0 = v.viewSettings();
    const QPoint p(v.width() / 2, v.barHeight() + 100);
    QSignalSpy changed(&v, &SceneView::viewSettingsChanged);
    QTest::mousePress(&v, Qt::LeftButton, {}, p);
    QTest::mouseMove(&v, p + QPoint(25, 10));
    QTest::mouseMove(&v, p + QPoint(50, 20));
    QTest::mouseRelease(&v, Qt::LeftButton, {}, p + QPoint(50, 20));
    QVERIFY(changed.size() >= 2);
    // 0.3 deg a pixel: 50 px right turns the azimuth by -15 deg, 20 px down raises by 6 deg.
    QCOMPARE(v.viewSettings().azimuth_deg, v0.azimuth_deg - 15.0);
    QCOMPARE(v.viewSettings().elevation_deg, v0.elevation_deg + 6.0);
    const QImage turned = frameAt(v, kT_s);
    keep(turned, "dragged");
    const double turnDiff = test::compareImages(before, turned, 48).fractionOver;
    qInfo("drag: %.3f of the pixels changed", turnDiff);
    QVERIFY(turnDiff > 0.05);

    QWheelEvent wheel(QPointF(p), QPointF(v.mapToGlobal(p)), QPoint(), QPoint(0, 120), Qt::NoButton,
                      Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(&v, &wheel);
    QCOMPARE(v.viewSettings().distance_m, v0.distance_m * 0.9);  // one notch closer
    const QImage zoomed = frameAt(v, kT_s);
    QVERIFY(test::compareImages(turned, zoomed, 48).fractionOver > 0.05);

    QTest::mouseDClick(&v, Qt::LeftButton, {}, p);
    QCOMPARE(v.viewSettings().azimuth_deg, v0.azimuth_deg);
    QCOMPARE(v.viewSettings().elevation_deg, v0.elevation_deg);
    QCOMPARE(v.viewSettings().distance_m, v0.distance_m);
    const QImage reset = frameAt(v, kT_s);
    const double resetDiff = test::compareImages(before, reset, 48).fractionOver;
    qInfo("after the double-click: %.4f of the pixels differ from the first frame", resetDiff);
    QVERIFY(resetDiff < 0.005);
  }

  void viewKindComboSwitchesToTheSensorView() {
    if (onOffscreen()) QSKIP("needs OpenGL (the osmesa ctest)");
    SceneView v;
    makeView(v);
    const QImage orbit = frameAt(v, kT_s, 3);
    auto* box = v.findChild<QComboBox*>(QStringLiteral("viewKindBox"));
    QVERIFY(box);
    QCOMPARE(box->currentText(), QStringLiteral("orbit"));
    QTest::keyClick(box, Qt::Key_Down);  // chase
    QTest::keyClick(box, Qt::Key_Down);  // sensor
    QCOMPARE(box->currentText(), QStringLiteral("sensor"));
    QCOMPARE(v.viewSettings().kind, ViewKind::Sensor);
    const QImage sensor = frameAt(v, kT_s);
    keep(sensor, "sensor");
    const double diff = test::compareImages(orbit, sensor, 48).fractionOver;
    // Through the camera the ground fills the picture: no starry background left.
    const double ground = brightShare(sensor, sensor.rect()), earth = brightShare(orbit, orbit.rect());
    qInfo("sensor vs orbit: %.3f of the pixels differ; not background: %.3f (sensor), %.3f (orbit)",
          diff, ground, earth);
    QVERIFY(diff > 0.08);
    QVERIFY(ground > 0.98);
    QVERIFY(earth < 0.8);
  }

  void telemetryBesideSimulation() {
    if (onOffscreen()) QSKIP("needs OpenGL (the osmesa ctest)");
    SceneView v;
    makeView(v, {640, 300});
    const QImage single = frameAt(v, kT_s, 3);
    QCOMPARE(single.width(), 640);
    QVERIFY(!v.sideBySide());
    v.setTelemetry(demoTelemetry(*demo_));
    QVERIFY(v.sideBySide());
    QCOMPARE(v.drive(), render::SceneDrive::Simulation);
    const QImage two = frameAt(v, kT_s, 2);
    keep(two, "beside_telemetry");
    const int pane = paneRect(v).width() / 2;
    QCOMPARE(two.width(), 2 * pane);
    QCOMPARE(two.height(), paneRect(v).height());
    const QImage left = two.copy(0, 0, pane, two.height()), right = two.copy(pane, 0, pane, two.height());
    // The overlay (top lines): "telemetry ... vs plan" on the left, "route 0 ..., closed loop"
    // on the right; the Earth in the middle nearly the same (same time, same camera).
    const QRect text(0, 0, pane, 5 * std::max(9, two.height() / 40) * 3 / 2);
    const double textDiff = test::compareImages(left.copy(text), right.copy(text), 48).fractionOver;
    const QRect middle(pane / 4, two.height() / 3, pane / 2, two.height() / 3);
    const double middleDiff = meanAbsIn(left, right, middle);
    qInfo("left vs right pane: overlay %.3f of the pixels differ, middle mean |diff| %.2f", textDiff,
          middleDiff);
    QVERIFY(textDiff > 0.03);
    QVERIFY(middleDiff < 3.0);
    // Off: one pane again.
    v.setSideBySide(false);
    QCOMPARE(frameAt(v, kT_s).width(), paneRect(v).width());
  }

  void playingKeepsTheEventLoopResponsive() {
    // Behaviour, not durations: a new time returns at once (its frame is built off the GUI
    // thread and shown later, by the event loop); while the clock plays at x10, frames keep
    // coming, each for a later time; after a pause the view settles on the paused time.
    if (onOffscreen()) QSKIP("needs OpenGL (the osmesa ctest)");
    SceneView v;
    makeView(v, {640, 400});
    frameAt(v, 535.0, 3);
    const int before = v.framesShown();
    v.setTime(536.0);
    QCOMPARE(v.framesShown(), before);  // nothing drawn inside setTime
    QTRY_VERIFY_WITH_TIMEOUT(v.framesShown() > before, 20000);
    TimeSource clock;
    clock.setSpan(535.0, 700.0);
    clock.setTime(536.0);
    clock.setSpeed(10.0);
    connect(&clock, &TimeSource::timeChanged, &v, &SceneView::setTime);
    int ticks = 0;
    connect(&clock, &TimeSource::timeChanged, this, [&] { ++ticks; });
    std::vector<double> frameTimes;  // the view's time when each frame came
    connect(&v, &SceneView::frameShown, this, [&] { frameTimes.push_back(v.time_s()); });
    clock.play();
    QTRY_VERIFY_WITH_TIMEOUT(frameTimes.size() >= 5 || !clock.isPlaying(), 120000);
    clock.pause();
    qInfo("x10: %zu frames for %d clock ticks, t = %.1f s", frameTimes.size(), ticks, v.time_s());
    QVERIFY(frameTimes.size() >= 5);
    QVERIFY(std::is_sorted(frameTimes.begin(), frameTimes.end()));
    QVERIFY(frameTimes.back() > frameTimes.front());
    // Settles on the paused time with a complete frame, the clock and the view agreeing.
    QTRY_VERIFY_WITH_TIMEOUT(v.complete() && v.time_s() == clock.time_s(), 20000);
    QVERIFY(v.time_s() > 536.0);
  }

  void placeholderWithoutOpenGl() {
    if (!onOffscreen()) QSKIP("the offscreen platform's case (ctest ui.scene_view_offscreen)");
    SceneView v;
    v.resize(480, 300);
    v.show();
    QVERIFY(QTest::qWaitForWindowExposed(&v));
    QVERIFY(!v.openGlAvailable());
    QCOMPARE(v.findChild<QLabel*>(QStringLiteral("fpsLabel"))->text(),
             QStringLiteral("no OpenGL on this platform"));
    v.setResult(demo_);
    v.setTime(kT_s);
    v.setTelemetry(demoTelemetry(*demo_));
    QTest::qWait(300);
    QCOMPARE(v.framesShown(), 0);
    QVERIFY(v.image().isNull());
    // The placeholder text is painted in the image area (light grey on the dark fill).
    const QImage shown = v.grab().toImage();
    keep(shown, "placeholder");
    const QRect area(0, v.barHeight(), v.width(), v.height() - v.barHeight());
    int text = 0, dark = 0;
    for (int y = area.top(); y <= area.bottom(); ++y)
      for (int x = area.left(); x <= area.right(); ++x) {
        const QRgb c = shown.pixel(x, y);
        text += qGray(c) > 120;
        dark += qRed(c) < 10 && qGreen(c) < 10 && qBlue(c) < 16;
      }
    qInfo("placeholder: %d text pixels, %d dark of %d", text, dark, area.width() * area.height());
    QVERIFY(text > 200);
    QVERIFY(dark > area.width() * area.height() / 2);
  }
};

int main(int argc, char** argv) {
  vizir::render::prepareRenderEnvironment();  // Qt 3D's OpenGL renderer, before the application
  QApplication app(argc, argv);
  SceneViewTest t;
  return QTest::qExec(&t, argc, argv);
}

#include "scene_view_test.moc"
