// Autosaver: writes a loadable recovery file for a modified document only, the startup check
// finds a recovery file newer than the document and ignores an older one, clean exit removes it.
#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include "core/mission/mission_json.hpp"
#include "tests/ui/ui_test_support.hpp"
#include "ui/document/autosaver.hpp"
#include "ui/document/mission_document.hpp"
#include "ui/document/replace_mission_command.hpp"
#include "ui/main_window/main_window.hpp"

using namespace vizir;
using namespace vizir::ui;

namespace {
void edit(MissionDocument& doc, double altitude_km) {
  Mission m = doc.mission();
  m.orbit.altitude_km = altitude_km;
  doc.undoStack()->push(new ReplaceMissionCommand(&doc, m, QStringLiteral("edit")));
}
void setMTime(const QString& path, const QDateTime& t) {
  QFile f(path);
  QVERIFY(f.open(QIODevice::ReadWrite));
  QVERIFY(f.setFileTime(t, QFileDevice::FileModificationTime));
}
}  // namespace

class AutosaverTest : public QObject {
  Q_OBJECT
  QTemporaryDir tmp_;
  QString recDir() const { return tmp_.filePath("recovery"); }

 private slots:
  void initTestCase() { test::isolateSettings(tmp_); }

  void defaultDirIsUnderAppData() {
    QVERIFY(Autosaver::defaultRecoveryDir().endsWith(QStringLiteral("/recovery")));
    QCOMPARE(Autosaver::recoveryPathFor(recDir(), tmp_.filePath("orbit.test.json")),
             recDir() + QStringLiteral("/orbit.test.autosave.json"));
    QCOMPARE(Autosaver::recoveryPathFor(recDir(), QString()),
             recDir() + QStringLiteral("/untitled.autosave.json"));
  }

  void writesOnlyWhenModified() {
    const QString p = tmp_.filePath("mission.json");
    test::writeMission(test::sampleMission(), p);
    MissionDocument doc;
    doc.open(p);
    Autosaver saver(&doc, recDir());
    QCOMPARE(saver.interval(), 30000);
    QVERIFY(!saver.autosaveNow());
    QVERIFY(!QFile::exists(saver.currentRecoveryPath()));
    edit(doc, 650.0);
    QVERIFY(saver.autosaveNow());
    QVERIFY(QFile::exists(saver.currentRecoveryPath()));
    QCOMPARE(loadMission(saver.currentRecoveryPath().toStdString()).orbit.altitude_km, 650.0);
    // the document itself is untouched and still modified
    QCOMPARE(loadMission(p.toStdString()).orbit.altitude_km, 600.0);
    QVERIFY(doc.isModified());
    saver.removeRecovery();
    QVERIFY(!QFile::exists(saver.currentRecoveryPath()));
  }

  void timerWritesRecoveryFile() {
    MissionDocument doc;
    Autosaver saver(&doc, recDir());
    saver.setInterval(20);
    edit(doc, 610.0);
    QTRY_VERIFY_WITH_TIMEOUT(QFile::exists(saver.currentRecoveryPath()), 5000);
    saver.removeRecovery();
  }

  void recoveryCheckComparesTimes() {
    const QString p = tmp_.filePath("check.json");
    test::writeMission(test::sampleMission(), p);
    QVERIFY(!Autosaver::findNewerRecovery(recDir(), p));
    MissionDocument doc;
    doc.open(p);
    Autosaver saver(&doc, recDir());
    edit(doc, 620.0);
    QVERIFY(saver.autosaveNow());
    const QString rec = saver.currentRecoveryPath();
    const QDateTime now = QDateTime::currentDateTime();
    setMTime(p, now.addSecs(-60));
    setMTime(rec, now);
    QCOMPARE(Autosaver::findNewerRecovery(recDir(), p).value_or(QString()), QFileInfo(rec).absoluteFilePath());
    setMTime(p, now.addSecs(60));  // saved after the autosave: the file wins
    QVERIFY(!Autosaver::findNewerRecovery(recDir(), p));
    saver.removeRecovery();
  }

  void windowOffersRecoveryAndCleanExitRemovesIt() {
    const QString p = tmp_.filePath("crash.json");
    test::writeMission(test::sampleMission(), p);
    const QString rec = Autosaver::recoveryPathFor(recDir(), p);
    QDir().mkpath(recDir());
    Mission newer = test::sampleMission();
    newer.orbit.altitude_km = 777.0;
    saveMission(newer, rec.toStdString());
    setMTime(p, QDateTime::currentDateTime().addSecs(-120));

    MainWindowOptions o;
    o.persistLayout = false;
    o.recoveryDir = recDir();
    MainWindow w(o);
    test::RecordingPrompts::Log log;
    w.setPrompts(std::make_unique<test::RecordingPrompts>(&log));
    QVERIFY(w.openFile(p));
    QCOMPARE(log.recoveryOffers, 1);
    QCOMPARE(w.document()->mission().orbit.altitude_km, 777.0);
    QVERIFY(w.document()->isModified());
    QCOMPARE(w.document()->path(), QFileInfo(p).absoluteFilePath());
    QVERIFY(w.close());  // the recording prompts answer Discard
    QCOMPARE(log.saveQuestions, 1);
    QVERIFY(!QFile::exists(rec));
  }
};

QTEST_MAIN(AutosaverTest)
#include "autosaver_test.moc"
