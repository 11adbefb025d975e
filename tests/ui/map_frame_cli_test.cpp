// vizir-cli map-frame against the library's own picture: the CLI's PNG (demo mission, a time,
// a size, a centre longitude) has exactly the pixels that ui::paintMap draws for the same
// mission, time, size and longitude in this process (one painter, the suite's fonts), and a
// picture of another time differs from it: the command's options reach the painter.
#include <QPainter>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include "tests/ui/image_compare.hpp"
#include "tests/ui/ui_test_support.hpp"
#include "ui/map/map_model.hpp"
#include "ui/map/map_painter.hpp"
#include "ui/map/map_view.hpp"

using namespace vizir;
using namespace vizir::ui;

namespace {

QImage libraryPicture(const ComputeResultPtr& result, double t_s, QSize size, double lon) {
  MapModel model;
  model.setMission(result->mission);
  model.setResult(result);
  model.setTime(t_s);
  MapView view;
  view.setSize(QSizeF(size));
  view.fitWorld(lon);
  QImage img(size, QImage::Format_RGB32);
  img.fill(Qt::black);
  QPainter p(&img);
  p.setRenderHint(QPainter::Antialiasing);
  paintMap(p, view, model);
  p.end();
  return img;
}

}  // namespace

class MapFrameCliTest : public QObject {
  Q_OBJECT
  QTemporaryDir tmp_;

 private slots:
  void initTestCase() { test::isolateSettings(tmp_); }

  void cliPictureIsThePaintersPicture() {
    const QString out = tmp_.filePath(QStringLiteral("map.png"));
    QProcess cli;
    cli.start(QStringLiteral(VIZIR_CLI), {QStringLiteral("map-frame"), test::demoMissionPath(),
                                          QStringLiteral("--at-time"), QStringLiteral("730"),
                                          QStringLiteral("--size"), QStringLiteral("400x200"),
                                          QStringLiteral("--lon"), QStringLiteral("10"),
                                          QStringLiteral("--out"), out});
    QVERIFY(cli.waitForFinished(120000));
    QVERIFY2(cli.exitCode() == 0, cli.readAllStandardError().constData());
    const QImage fromCli(out);
    QCOMPARE(fromCli.size(), QSize(400, 200));
    const ComputeResultPtr demo = test::computeDemo();
    const auto same = test::compareImages(fromCli, libraryPicture(demo, 730.0, {400, 200}, 10.0), 0);
    qInfo("CLI vs library at 730 s: mean |diff| %.4f, %.4f %% of pixels differ", same.meanAbs, 100 * same.fractionOver);
    QVERIFY(same.sameSize);
    QCOMPARE(same.fractionOver, 0.0);
    // Another time (the satellite and the swath elsewhere) or another centre: another picture.
    QVERIFY(test::compareImages(fromCli, libraryPicture(demo, 760.0, {400, 200}, 10.0), 0).fractionOver > 0.0);
    QVERIFY(test::compareImages(fromCli, libraryPicture(demo, 730.0, {400, 200}, 0.0), 0).fractionOver > 0.01);
  }
};

QTEST_MAIN(MapFrameCliTest)
#include "map_frame_cli_test.moc"
