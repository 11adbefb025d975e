// Mission parameter forms: a field edit is one undoable command, an out-of-range value is kept
// and flagged under its section with the validator's (vizir-cli check) message, the arrays table
// edits the camera's arrays, and undo brings the form back.
#include <QDoubleSpinBox>
#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>

#include "core/mission/mission_json.hpp"
#include "tests/ui/ui_test_support.hpp"
#include "ui/document/mission_document.hpp"
#include "ui/panels/mission_form_panel.hpp"
#include "ui/panels/orbit_source_form.hpp"
#include "ui/util/field_problems.hpp"

using namespace vizir;
using namespace vizir::ui;

class MissionFormTest : public QObject {
  Q_OBJECT
  QTemporaryDir tmp_;

 private slots:
  void initTestCase() { test::isolateSettings(tmp_); }

  void fieldsEditUndoablyWithInlineValidation() {
    MissionDocument doc;
    doc.open(test::demoMissionPath());
    MissionFormPanel panel(&doc);
    QDoubleSpinBox* alt = panel.field(QStringLiteral("/orbit/altitude_km"));
    QVERIFY(alt);
    QCOMPARE(alt->value(), 600.0);
    QCOMPARE(alt->suffix(), QStringLiteral(" km"));
    QVERIFY(panel.problems(QStringLiteral("/orbit"))->text().isEmpty());
    alt->setValue(100.0);
    QCOMPARE(doc.mission().orbit.altitude_km, 100.0);
    QCOMPARE(doc.undoStack()->count(), 1);
    const QString expected = QString::fromStdString(validateMission(doc.mission(), "mission").front());
    QCOMPARE(expected, QStringLiteral("mission: /orbit/altitude_km: altitude 100 is outside [150, 40000]"));
    QCOMPARE(panel.problems(QStringLiteral("/orbit"))->text(), expected);
    QVERIFY(panel.problems(QStringLiteral("/camera"))->text().isEmpty());
    doc.undoStack()->undo();
    QCOMPARE(alt->value(), 600.0);
    QVERIFY(panel.problems(QStringLiteral("/orbit"))->text().isEmpty());

    panel.field(QStringLiteral("/controller/bandwidth_hz"))->setValue(0.2);
    QCOMPARE(doc.mission().controller.bandwidth_hz.value_or(0), 0.2);
    QCOMPARE(doc.mission().controller.damping.value_or(0), 0.9);

    QTableWidget* arrays = panel.arraysTable();
    QCOMPARE(arrays->rowCount(), 3);
    QCOMPARE(arrays->item(1, 0)->text(), QStringLiteral("36"));
    arrays->item(1, 0)->setText(QStringLiteral("30.5"));
    QCOMPARE(doc.mission().camera.arrays[1].x_mm, 30.5);
    arrays->item(1, 2)->setText(QStringLiteral("abc"));  // not a number: restored
    QCOMPARE(arrays->item(1, 2)->text(), QStringLiteral("36.9"));
    QCOMPARE(doc.mission().camera.arrays[1].half_length_mm, 36.9);
    doc.undoStack()->undo();
    QCOMPARE(doc.mission().camera.arrays[1].x_mm, 36.0);
  }

  void orbitKindsTleAndEphemeris() {
    MissionDocument doc;
    doc.open(QStringLiteral(VIZIR_SOURCE_DIR "/resources/missions/sentinel2a_tle.json"));
    MissionFormPanel panel(&doc);
    OrbitSourceForm* src = panel.orbitSource();
    QVERIFY(src);
    QCOMPARE(src->kindBox()->currentText(), QStringLiteral("tle"));
    QLineEdit* l1 = src->textField(QStringLiteral("/orbit/tle_line1"));
    QVERIFY(l1 && !isMarked(l1));
    QCOMPARE(l1->text().toStdString(), doc.mission().orbit.tle_line1);
    // A wrong checksum is flagged as it is typed, with check's pointer and column.
    const QString good = l1->text();
    QString bad = good;
    bad[68] = QChar('0');
    l1->selectAll();
    QTest::keyClicks(l1, bad);
    QVERIFY(isMarked(l1));
    QVERIFY2(l1->toolTip().contains(QStringLiteral("/orbit/tle_line1: column 69: checksum 0")),
             qPrintable(l1->toolTip()));
    QCOMPARE(doc.undoStack()->count(), 0);  // not committed yet
    QTest::keyClick(l1, Qt::Key_Return);
    QCOMPARE(QString::fromStdString(doc.mission().orbit.tle_line1), bad);
    QVERIFY(panel.problems(QStringLiteral("/orbit"))->text().contains(QStringLiteral("column 69")));
    doc.undoStack()->undo();
    QCOMPARE(l1->text(), good);
    QVERIFY(!isMarked(l1));

    // Ephemeris: the file field is flagged until it names a readable file.
    src->kindBox()->setCurrentIndex(src->kindBox()->findText(QStringLiteral("ephemeris")));
    QCOMPARE(doc.mission().orbit.kind, OrbitKind::Ephemeris);
    QLineEdit* file = src->textField(QStringLiteral("/orbit/file"));
    QVERIFY(isMarked(file));
    QVERIFY2(file->toolTip().contains(QStringLiteral("the ephemeris file is not given")), qPrintable(file->toolTip()));
    QVERIFY(src->browseButton());
    file->setFocus();
    QTest::keyClicks(file, QStringLiteral("demo.json"));  // beside the mission file: readable
    QTest::keyClick(file, Qt::Key_Return);
    QCOMPARE(doc.mission().orbit.ephemeris_file, std::string("demo.json"));
    QVERIFY(!isMarked(file));
    QCOMPARE(panel.field(QStringLiteral("/orbit/altitude_km"))->isVisibleTo(&panel), false);
    doc.undoStack()->undo();
    doc.undoStack()->undo();
    QCOMPARE(doc.mission().orbit.kind, OrbitKind::Tle);
  }
};

QTEST_MAIN(MissionFormTest)
#include "mission_form_test.moc"
