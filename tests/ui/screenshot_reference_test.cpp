// The main window with the demo mission computed, at t = 730 s (the orthodromic route being
// imaged), 1280x800, compared with tests/data/ui/main_window_demo.png within a tolerance; and
// the map painter alone on a QImage (the path the CLI's picture export takes), compared with
// map_demo.png. Regenerate both with VIZIR_UPDATE_REFERENCE=1 after an intended change, and look.
#include <QPainter>
#include <QTemporaryDir>
#include <QtTest>

#include "tests/ui/image_compare.hpp"
#include "tests/ui/ui_test_support.hpp"
#include "ui/document/mission_document.hpp"
#include "ui/main_window/main_window.hpp"
#include "ui/map/map_model.hpp"
#include "ui/map/map_painter.hpp"
#include "ui/map/map_view.hpp"
#include "ui/worker/compute_controller.hpp"

using namespace vizir;
using namespace vizir::ui;

namespace {
const QString kRefDir = QStringLiteral(VIZIR_SOURCE_DIR "/tests/data/ui/");
constexpr double kMaxMeanAbs = 3.0;        // of 255
constexpr double kMaxFractionOver = 0.02;  // 2 % of the pixels may differ clearly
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
    const QImage shot = w.grab().toImage();
    const QString problem = test::checkAgainstReference(shot, kRefDir + "main_window_demo.png",
                                                        kMaxMeanAbs, kMaxFractionOver);
    QVERIFY2(problem.isEmpty(), qPrintable(problem));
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
    view.setCentre(45.0, 152.0);
    view.zoomAt(QPointF(400, 250), 0.012 / view.degPerPx());  // 0.012 deg per pixel
    QImage img(800, 500, QImage::Format_RGB32);
    QPainter p(&img);
    paintMap(p, view, model);
    p.end();
    const QString problem = test::checkAgainstReference(img, kRefDir + "map_demo.png",
                                                        kMaxMeanAbs, kMaxFractionOver);
    QVERIFY2(problem.isEmpty(), qPrintable(problem));
  }
};

QTEST_MAIN(ScreenshotReferenceTest)
#include "screenshot_reference_test.moc"
