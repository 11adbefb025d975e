// The main window with the demo mission computed, at t = 730 s (the orthodromic route being
// imaged), 1280x800, compared with tests/data/ui/main_window_demo.png within a tolerance; and
// the map painter alone on a QImage (the path the CLI's picture export takes), compared with
// map_demo.png; a route out of reach is painted red. Regenerate both with VIZIR_UPDATE_REFERENCE=1 after an intended change, and look.
#include <QPainter>
#include <QPlainTextEdit>
#include <QTemporaryDir>
#include <QLabel>
#include <QStatusBar>
#include <QtTest>

#include "tests/ui/image_compare.hpp"
#include "tests/ui/ui_test_support.hpp"
#include "ui/document/mission_document.hpp"
#include "ui/main_window/main_window.hpp"
#include "ui/map/map_model.hpp"
#include "ui/map/map_painter.hpp"
#include "ui/map/map_view.hpp"
#include "core/mission/mission_json.hpp"
#include "ui/worker/compute_controller.hpp"

using namespace vizir;
using namespace vizir::ui;

namespace {
const QString kRefDir = QStringLiteral(VIZIR_SOURCE_DIR "/tests/data/ui/");
// Tight: on one machine the pictures are identical (the messages' clock times are cleared);
// a 40 s change of time moves the footprint and swath by 0.06 % of the window's pixels.
constexpr double kMaxMeanAbs = 0.5;          // of 255
constexpr double kMaxFractionOver = 0.0003;  // 0.03 % of the pixels may differ clearly
}  // namespace

class ScreenshotReferenceTest : public QObject {
  Q_OBJECT
  QTemporaryDir tmp_;
  test::RecordingPrompts::Log log_;

 private slots:
  void initTestCase() { test::isolateSettings(tmp_); }

  void mainWindowWithDemo() {
    MainWindowOptions o;
    o.persistLayout = false;
    o.autosave = false;
    MainWindow w(o);
    w.setPrompts(std::make_unique<test::RecordingPrompts>(&log_));
    QVERIFY(w.openFile(test::demoMissionPath()));
    w.computeNow();
    QVERIFY(w.computation()->result());
    QVERIFY(w.computation()->result()->errors.empty());
    w.setMissionTime(730.0);
    w.resize(1280, 800);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.messages()->clear();  // they carry clock times
    // The status bar shows the file's full path, which depends on where the tree is checked out.
    for (QLabel* label : w.statusBar()->findChildren<QLabel*>())
      if (label->text().endsWith(QStringLiteral("demo.json"))) label->setText(QStringLiteral("demo.json"));
    QApplication::processEvents();
    const QImage shot = w.grab().toImage();
    const QString problem = test::checkAgainstReference(shot, kRefDir + "main_window_demo.png",
                                                        kMaxMeanAbs, kMaxFractionOver);
    QVERIFY2(problem.isEmpty(), qPrintable(problem));
    // The tolerance sees a change of time: another footprint, swath and caption.
    if (qEnvironmentVariableIntValue("VIZIR_UPDATE_REFERENCE") != 1) {
      w.setMissionTime(770.0);
      QApplication::processEvents();
      const auto d = test::compareImages(w.grab().toImage(), QImage(kRefDir + "main_window_demo.png"));
      qInfo("t = 770 s against the 730 s reference: mean %.3f, %.4f %% over", d.meanAbs,
            100.0 * d.fractionOver);
      QVERIFY(d.meanAbs > kMaxMeanAbs || d.fractionOver > kMaxFractionOver);
    }
  }

  void mapPainterOnAnImage() {
    MainWindowOptions o;
    o.persistLayout = false;
    o.autosave = false;
    MainWindow w(o);
    QVERIFY(w.openFile(test::demoMissionPath()));
    w.computeNow();
    MapModel model;
    model.setMission(w.document()->mission());
    model.setResult(w.computation()->result());
    model.setTime(730.0);
    MapView view;
    view.setSize(QSizeF(800, 500));
    view.setCentre(45.0, 8.0);  // the demo routes over Europe
    view.zoomAt(QPointF(400, 250), 0.012 / view.degPerPx());  // 0.012 deg per pixel
    QImage img(800, 500, QImage::Format_RGB32);
    QPainter p(&img);
    paintMap(p, view, model);
    p.end();
    const QString problem = test::checkAgainstReference(img, kRefDir + "map_demo.png",
                                                        kMaxMeanAbs, kMaxFractionOver);
    QVERIFY2(problem.isEmpty(), qPrintable(problem));
    if (qEnvironmentVariableIntValue("VIZIR_UPDATE_REFERENCE") != 1) {
      model.setTime(770.0);
      QPainter p2(&img);
      paintMap(p2, view, model);
      p2.end();
      const auto d = test::compareImages(img, QImage(kRefDir + "map_demo.png"));
      qInfo("map at t = 770 s against the 730 s reference: mean %.3f, %.4f %% over", d.meanAbs,
            100.0 * d.fractionOver);
      QVERIFY(d.meanAbs > kMaxMeanAbs || d.fractionOver > kMaxFractionOver);
    }
  }

  void routeOutOfReachIsRed() {
    Mission m = loadMission(test::demoMissionPath().toStdString());
    m.routes[1].points_deg = {{-43.5, -30.0}, {-47.4, -31.1}};  // the other side of the Earth
    const ComputeResultPtr r = computeMission(m);
    QVERIFY(!r->routes[1].error.empty());
    MapModel model;
    model.setMission(m);
    MapView view;
    view.setSize(QSizeF(720, 360));
    view.fitWorld();
    auto colourAt = [&](const LatLonDeg& p) {
      QImage img(720, 360, QImage::Format_RGB32);
      QPainter painter(&img);
      paintMap(painter, view, model);
      painter.end();
      return img.pixelColor(view.toScreen(p.lat_deg, p.lon_deg).toPoint());
    };
    const LatLonDeg a = m.routes[1].points_deg[0];
    QCOMPARE(colourAt(a), QColor(255, 210, 40));  // before any computation: the route colour
    model.setResult(r);
    QCOMPARE(colourAt(a), QColor(230, 40, 40));  // out of reach: red
  }
};

QTEST_MAIN(ScreenshotReferenceTest)
#include "screenshot_reference_test.moc"
