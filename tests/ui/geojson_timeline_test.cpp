// GeoJSON routes: export then import gives the same routes (coordinates swapped to [lon, lat]
// and back), kinds follow from geometries, errors name the file and the feature; the File
// menu's import is one undoable command. Timeline: the slider, route jumps and playback drive
// the one TimeSource, and the map follows it.
#include <QComboBox>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonArray>
#include <QSlider>
#include <QTemporaryDir>
#include <QToolButton>
#include <QtTest>
#include <algorithm>
#include <vector>

#include "core/mission/mission_json.hpp"
#include "core/util/errors.hpp"
#include "tests/ui/ui_test_support.hpp"
#include "ui/document/geojson_routes.hpp"
#include "ui/document/mission_document.hpp"
#include "ui/main_window/main_window.hpp"
#include "ui/map/map_model.hpp"
#include "ui/timeline/time_source.hpp"
#include "ui/timeline/timeline_widget.hpp"

using namespace vizir;
using namespace vizir::ui;

class GeoJsonTimelineTest : public QObject {
  Q_OBJECT
  QTemporaryDir tmp_;
  test::RecordingPrompts::Log log_;

 private slots:
  void initTestCase() { test::isolateSettings(tmp_); }

  void roundTrip() {
    Mission m = test::sampleMission();
    RouteSpec area;
    area.kind = RouteKind::Area;
    area.law = LawKind::RouteFollowing;
    area.start_s = 2000;
    area.polygon_deg = {{10, 20}, {11, 20}, {10.5, 21.5}};
    RouteSpec stereo;
    stereo.kind = RouteKind::Stereo;
    stereo.law = LawKind::RouteFollowing;
    stereo.start_s = 2500;
    stereo.target_deg = {-33.9, 151.2};
    stereo.convergence_deg = 25;
    m.routes.push_back(area);
    m.routes.push_back(stereo);
    const QByteArray text = routesToGeoJson(m.routes);
    const QJsonObject root = QJsonDocument::fromJson(text).object();
    QCOMPARE(root["type"].toString(), QStringLiteral("FeatureCollection"));
    const QJsonArray f = root["features"].toArray();
    QCOMPARE(f.size(), static_cast<int>(m.routes.size()));
    QVERIFY(f[0].toObject()["geometry"].isNull());  // the track
    const QJsonObject point = f[4].toObject()["geometry"].toObject();
    QCOMPARE(point["type"].toString(), QStringLiteral("Point"));
    QCOMPARE(point["coordinates"].toArray()[0].toDouble(), 151.2);  // lon first
    const QJsonArray ring = f[3].toObject()["geometry"].toObject()["coordinates"].toArray()[0].toArray();
    QCOMPARE(ring.size(), 4);  // closed
    const std::vector<RouteSpec> back = routesFromGeoJson(text, QStringLiteral("x.geojson"));
    Mission m2 = m;
    m2.routes = back;
    QCOMPARE(QString::fromStdString(missionToJson(m2)), QString::fromStdString(missionToJson(m)));
  }

  void kindsFromGeometryAndErrors() {
    const QByteArray text = R"({"type": "FeatureCollection", "features": [
      {"type": "Feature", "properties": {}, "geometry": {"type": "LineString", "coordinates": [[37, 55], [38.5, 56]]}},
      {"type": "Feature", "properties": {"start_s": 900}, "geometry": {"type": "LineString", "coordinates": [[36, 54], [36.8, 54.5], [37.1, 55.2]]}},
      {"type": "Feature", "properties": {}, "geometry": {"type": "Point", "coordinates": [2.35, 48.85]}}]})";
    const auto r = routesFromGeoJson(text, QStringLiteral("in.geojson"));
    QCOMPARE(r.size(), size_t(3));
    QCOMPARE(r[0].kind, RouteKind::Orthodromic);
    QCOMPARE(r[0].points_deg[1].lat_deg, 56.0);
    QCOMPARE(r[1].kind, RouteKind::Curve);
    QCOMPARE(r[1].start_s, 900.0);
    QCOMPARE(r[2].kind, RouteKind::Stereo);
    QCOMPARE(r[2].law, LawKind::RouteFollowing);
    try {
      routesFromGeoJson(R"({"type": "FeatureCollection", "features": [{"type": "Feature",
        "properties": {}, "geometry": {"type": "LineString", "coordinates": [[37, 95], [38, 56]]}}]})",
                        QStringLiteral("bad.geojson"));
      QFAIL("no error");
    } catch (const InputError& e) {
      QCOMPARE(QString::fromUtf8(e.what()),
               QStringLiteral("bad.geojson: /features/0/geometry/coordinates/0: latitude 95 is outside [-90, 90]"));
    }
    QVERIFY_THROWS_EXCEPTION(InputError, routesFromGeoJson("{", QStringLiteral("cut.geojson")));
  }

  void importFromTheWindowIsUndoable() {
    MainWindowOptions o;
    o.persistLayout = false;
    o.autosave = false;
    MainWindow w(o);
    w.setPrompts(std::make_unique<test::RecordingPrompts>(&log_));
    const QString p = tmp_.filePath("routes.geojson");
    Mission src = test::sampleMission();
    saveMission(src, tmp_.filePath("src.json").toStdString());
    QVERIFY(w.openFile(tmp_.filePath("src.json")));
    QVERIFY(w.exportGeoJsonFile(p));
    w.newMission();
    QVERIFY(w.importGeoJsonFile(p));
    QCOMPARE(w.document()->mission().routes.size(), src.routes.size());
    w.document()->undoStack()->undo();
    QVERIFY(w.document()->mission().routes.empty());
    test::writeText(tmp_.filePath("broken.geojson"), "[1, 2]");
    QVERIFY(!w.importGeoJsonFile(tmp_.filePath("broken.geojson")));
    QCOMPARE(log_.errorLines.size(), 1);
    QVERIFY(log_.errorLines.first().contains(QStringLiteral("broken.geojson: /: expected a FeatureCollection")));
  }

  void timelineDrivesTheTime() {
    MainWindowOptions o;
    o.persistLayout = false;
    o.autosave = false;
    MainWindow w(o);
    w.setPrompts(std::make_unique<test::RecordingPrompts>(&log_));
    QVERIFY(w.openFile(test::demoMissionPath()));
    w.computeNow();
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    TimeSource* t = w.timeSource();
    auto* tl = w.findChild<TimelineWidget*>(QStringLiteral("timeline"));
    QVERIFY(tl);
    QVERIFY(t->start_s() <= 535.0 && t->end_s() >= 980.0);
    // Jump to route 1.
    tl->routeBox()->setCurrentIndex(2);
    emit tl->routeBox()->activated(2);
    QCOMPARE(t->time_s(), 700.0);
    QCOMPARE(w.mapModel()->time_s(), 700.0);
    QCOMPARE(w.missionTime().value_or(-1), 700.0);
    // The slider.
    tl->slider()->setValue(tl->slider()->value() + 100);  // 0.1 s steps
    QVERIFY(std::abs(t->time_s() - 710.0) < 1e-6);
    QCOMPARE(w.mapModel()->activeRoute(), 1);
    // Playback at x1000 moves the time forward (however long the machine takes for it), the
    // map follows every step, and the play button stops it where it is.
    tl->speedBox()->setCurrentIndex(3);
    QCOMPARE(t->speed(), 1000.0);
    std::vector<double> times;
    connect(t, &TimeSource::timeChanged, this, [&](double s) {
      times.push_back(s);
      QCOMPARE(w.mapModel()->time_s(), s);
    });
    QTest::mouseClick(tl->playButton(), Qt::LeftButton);
    QVERIFY(t->isPlaying());
    QTRY_VERIFY_WITH_TIMEOUT(t->time_s() > 800.0, 60000);
    // A loaded machine's long ticks may have carried it to the span's end, where it stops.
    if (t->isPlaying()) QTest::mouseClick(tl->playButton(), Qt::LeftButton);
    QVERIFY(!t->isPlaying());
    QVERIFY(t->time_s() <= t->end_s());
    QVERIFY(!times.empty());
    QVERIFY(std::is_sorted(times.begin(), times.end()));
    const double stopped = t->time_s();
    QCoreApplication::processEvents();
    QCOMPARE(t->time_s(), stopped);
    QCOMPARE(w.mapModel()->time_s(), t->time_s());
  }
};

QTEST_MAIN(GeoJsonTimelineTest)
#include "geojson_timeline_test.moc"
