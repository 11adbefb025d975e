// MissionDocument: open/save round trip byte for byte, failed open keeps the old mission,
// modified flag follows the undo stack's clean state, signals.
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include "core/mission/mission_json.hpp"
#include "tests/ui/ui_test_support.hpp"
#include "ui/document/mission_document.hpp"
#include "ui/document/replace_mission_command.hpp"

using namespace vizir;
using namespace vizir::ui;

class MissionDocumentTest : public QObject {
  Q_OBJECT
  QTemporaryDir tmp_;

 private slots:
  void initTestCase() { test::isolateSettings(tmp_); }

  void newDocumentIsUntitledAndClean() {
    MissionDocument doc;
    QVERIFY(doc.path().isEmpty());
    QCOMPARE(doc.displayName(), QStringLiteral("untitled"));
    QVERIFY(!doc.isModified());
    QCOMPARE(doc.undoStack()->count(), 0);
  }

  void saveThenReloadIsByteIdentical() {
    const QString a = tmp_.filePath("a.json"), b = tmp_.filePath("b.json");
    test::writeMission(test::sampleMission(), a);
    MissionDocument doc;
    doc.open(a);
    QCOMPARE(doc.mission().routes.size(), std::size_t(3));
    doc.saveAs(b);
    QCOMPARE(test::readAll(b), test::readAll(a));
    MissionDocument again;
    again.open(b);
    const QString c = tmp_.filePath("c.json");
    again.saveAs(c);
    QCOMPARE(test::readAll(c), test::readAll(b));
  }

  void demoMissionRoundTripsIfPresent() {
    const QString demo = test::demoMissionPath();
    if (demo.isEmpty()) QSKIP("resources/missions/demo.json not in this tree yet");
    MissionDocument doc;
    doc.open(demo);
    const QString out = tmp_.filePath("demo_saved.json");
    doc.saveAs(out);
    MissionDocument again;
    again.open(out);
    const QString out2 = tmp_.filePath("demo_saved2.json");
    again.saveAs(out2);
    QCOMPARE(test::readAll(out2), test::readAll(out));
  }

  void failedOpenKeepsMissionAndPath() {
    const QString good = tmp_.filePath("good.json"), bad = tmp_.filePath("bad.json");
    test::writeMission(test::sampleMission(), good);
    test::writeText(bad, R"({"format": "vizir-scenario/1", "routes": [{"kind": "track", "start_s": "soon"}]})");
    MissionDocument doc;
    doc.open(good);
    QSignalSpy changed(&doc, &MissionDocument::missionChanged);
    QSignalSpy moved(&doc, &MissionDocument::pathChanged);
    bool threw = false;
    try {
      doc.open(bad);
    } catch (const ScenarioError& e) {
      threw = true;
      QVERIFY(!e.messages().empty());
    }
    QVERIFY(threw);
    QCOMPARE(changed.count(), 0);
    QCOMPARE(moved.count(), 0);
    QCOMPARE(doc.path(), QFileInfo(good).absoluteFilePath());
    QCOMPARE(doc.mission().routes.size(), std::size_t(3));
  }

  void modifiedFollowsUndoStack() {
    const QString p = tmp_.filePath("m.json");
    test::writeMission(test::sampleMission(), p);
    MissionDocument doc;
    doc.open(p);
    QSignalSpy modified(&doc, &MissionDocument::modifiedChanged);
    QSignalSpy changed(&doc, &MissionDocument::missionChanged);
    Mission edited = doc.mission();
    edited.orbit.altitude_km = 700.0;
    doc.undoStack()->push(new ReplaceMissionCommand(&doc, edited, QStringLiteral("Change altitude")));
    QVERIFY(doc.isModified());
    QCOMPARE(doc.mission().orbit.altitude_km, 700.0);
    QCOMPARE(modified.count(), 1);
    QCOMPARE(modified.last().first().toBool(), true);
    QCOMPARE(changed.count(), 1);
    doc.undoStack()->undo();
    QVERIFY(!doc.isModified());
    QCOMPARE(doc.mission().orbit.altitude_km, 600.0);
    doc.undoStack()->redo();
    QVERIFY(doc.isModified());
    doc.save();
    QVERIFY(!doc.isModified());
    MissionDocument reread;
    reread.open(p);
    QCOMPARE(reread.mission().orbit.altitude_km, 700.0);
  }

  void recoveredContentIsModified() {
    MissionDocument doc;
    doc.adoptRecovered(test::sampleMission(), tmp_.filePath("x.json"));
    QVERIFY(doc.isModified());
    QCOMPARE(doc.displayName(), QStringLiteral("x"));
    doc.newMission();
    QVERIFY(!doc.isModified());
    QVERIFY(doc.mission().routes.empty());
  }
};

QTEST_GUILESS_MAIN(MissionDocumentTest)
#include "mission_document_test.moc"
