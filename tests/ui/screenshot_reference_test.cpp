// The main window with the demo mission computed, at t = 730 s (the orthodromic route being
// imaged), 1280x800: its layout (the map in the centre taking most of the window, the Mission
// and Messages docks beside it, nothing overlapping or outside), the map widget showing exactly
// the painter's picture at whatever size the layout gave it, the summary naming the mission,
// and a change of time changing the map. No whole-window pixel reference: dock widths follow
// text metrics and the order in which results arrive, so such a picture failed on other machines
// and between runs. The map painter alone on a QImage (the path of the CLI's
// picture) is compared with map_demo.png at a fixed size, under the suite's fonts
// (tests/fonts); a route out of reach is painted red. Regenerate map_demo.png with
// VIZIR_UPDATE_REFERENCE=1 after an intended change, and look.
#include <QDockWidget>
#include <QPainter>
#include <QPlainTextEdit>
#include <QTemporaryDir>
#include <QLabel>
#include <QStatusBar>
#include <QtTest>
#include <vector>

#include "tests/ui/image_compare.hpp"
#include "tests/ui/ui_test_support.hpp"
#include "ui/document/mission_document.hpp"
#include "ui/main_window/main_window.hpp"
#include "ui/map/map_model.hpp"
#include "ui/map/map_painter.hpp"
#include "ui/map/map_view.hpp"
#include "ui/map/map_widget.hpp"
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
    QApplication::processEvents();
    // Layout: the map in the centre, the largest part of the window; the planning docks on the
    // right, the results under the map, all visible, inside the window, none overlapping the map
    // or each other.
    MapWidget* map = w.mapWidget();
    const QRect window = w.rect();
    const QRect mapRect(map->mapTo(&w, QPoint(0, 0)), map->size());
    qInfo("window %dx%d, map %dx%d at (%d, %d)", window.width(), window.height(), mapRect.width(),
          mapRect.height(), mapRect.x(), mapRect.y());
    QVERIFY(window.contains(mapRect));
    QVERIFY(mapRect.width() >= window.width() / 2);
    QVERIFY(mapRect.height() >= window.height() * 2 / 5);
    auto* plots = w.findChild<QDockWidget*>(QStringLiteral("plotsDock"));
    QVERIFY(plots && plots->isVisible());
    const QRect plotsRect(plots->mapTo(&w, QPoint(0, 0)), plots->size());
    QVERIFY(window.contains(plotsRect));
    QVERIFY(plotsRect.top() >= mapRect.bottom());  // the results under the map
    QVERIFY(plotsRect.height() > 150);
    std::vector<QRect> docks;
    for (const char* name : {"missionDock", "messagesDock"}) {
      auto* dock = w.findChild<QDockWidget*>(QString::fromLatin1(name));
      QVERIFY2(dock && dock->isVisible(), name);
      const QRect r(dock->mapTo(&w, QPoint(0, 0)), dock->size());
      QVERIFY2(window.contains(r), name);
      QVERIFY2(!r.intersects(mapRect), name);
      QVERIFY2(r.left() >= mapRect.right(), name);  // right of the map
      QVERIFY2(r.width() > 100 && r.height() > 50, name);
      for (const QRect& other : docks) QVERIFY2(!r.intersects(other), name);
      docks.push_back(r);
    }
    QVERIFY(w.messages()->isVisible());
    // The summary names the mission and its routes.
    auto* summary = w.findChild<QWidget*>(QStringLiteral("missionSummary"));
    QVERIFY(summary);
    QString text;
    for (QLabel* l : summary->findChildren<QLabel*>()) text += l->text() + QLatin1Char('\n');
    QVERIFY2(text.contains(QStringLiteral("demo")), qPrintable(text));
    QVERIFY2(text.contains(QStringLiteral("3 routes")), qPrintable(text));
    // The map widget shows the painter's picture of the window's model, pixel for pixel.
    auto painted = [&] {
      QImage img(map->size(), QImage::Format_RGB32);
      img.fill(Qt::black);
      QPainter p(&img);
      paintMap(p, map->view(), *map->model());
      return img;
    };
    const QImage shown730 = map->grab().toImage();
    const auto d730 = test::compareImages(shown730, painted(), 0);
    QVERIFY(d730.sameSize);
    QCOMPARE(d730.fractionOver, 0.0);
    QCOMPARE(map->model()->time_s(), 730.0);
    // A change of time reaches the map: another footprint, swath and caption.
    w.setMissionTime(770.0);
    QApplication::processEvents();
    QCOMPARE(map->model()->time_s(), 770.0);
    const auto moved = test::compareImages(map->grab().toImage(), shown730, 48);
    qInfo("map at 770 s against 730 s: %.4f %% of the pixels differ clearly", 100.0 * moved.fractionOver);
    QVERIFY(moved.fractionOver > 0.0001);
    QCOMPARE(test::compareImages(map->grab().toImage(), painted(), 0).fractionOver, 0.0);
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
