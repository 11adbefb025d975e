// MainWindow: opening fills the summary panel, a malformed mission is reported with its JSON
// path and changes nothing, title and modified marker, recent files menu, status bar.
#include <QDockWidget>
#include <QFile>
#include <QLabel>
#include <QMenu>
#include <QTemporaryDir>
#include <QTreeWidget>
#include <QtTest>

#include "tests/ui/ui_test_support.hpp"
#include "ui/document/mission_document.hpp"
#include "ui/document/recent_files.hpp"
#include "ui/document/replace_mission_command.hpp"
#include "ui/main_window/main_window.hpp"
#include "ui/panels/mission_parameters_tree.hpp"
#include "ui/panels/mission_summary_panel.hpp"
#include "ui/panels/route_table.hpp"

using namespace vizir;
using namespace vizir::ui;

namespace {

QTreeWidgetItem* findRow(QTreeWidget* tree, const QString& key) {
  const auto items = tree->findItems(key, Qt::MatchExactly | Qt::MatchRecursive, 0);
  return items.isEmpty() ? nullptr : items.first();
}

QStringList rowTexts(const QTreeWidgetItem* it) {
  QStringList out;
  for (int c = 0; c < it->columnCount(); ++c) out << it->text(c);
  return out;
}

QStringList recentMenuTexts(QMenu* m) {
  QStringList out;
  for (QAction* a : m->actions())
    if (a->data().isValid()) out << a->data().toString();
  return out;
}

}  // namespace

class MainWindowTest : public QObject {
  Q_OBJECT
  QTemporaryDir tmp_;
  test::RecordingPrompts::Log log_;

  std::unique_ptr<MainWindow> makeWindow() {
    MainWindowOptions o;
    o.persistLayout = false;
    o.recoveryDir = tmp_.filePath("recovery");
    auto w = std::make_unique<MainWindow>(o);
    log_ = {};
    w->setPrompts(std::make_unique<test::RecordingPrompts>(&log_));
    return w;
  }

 private slots:
  void initTestCase() { test::isolateSettings(tmp_); }
  void init() { RecentFiles().clear(); }

  void openFillsSummaryPanel() {
    const QString p = tmp_.filePath("sample.json");
    test::writeMission(test::sampleMission(), p);
    auto w = makeWindow();
    QVERIFY(w->openFile(p));
    RouteTable* routes = w->summaryPanel()->routeTable();
    QCOMPARE(routes->topLevelItemCount(), 3);
    QCOMPARE(rowTexts(routes->topLevelItem(0)),
             (QStringList{"0", "", "track", "alignment", "535 s", "80 s", "roll -30°, pitch 20°"}));
    QCOMPARE(rowTexts(routes->topLevelItem(2)),
             (QStringList{"2", "river", "curve", "route_following", "900 s", "from length",
                          "3 points, 54°, 36° → 55.2°, 37.1°"}));
    QCOMPARE(routes->topLevelItem(0)->toolTip(0),
             QStringLiteral("track · alignment · start 535 s · duration 80 s"));
    QTreeWidget* tree = w->summaryPanel()->parametersTree();
    QCOMPARE(findRow(tree, QStringLiteral("Epoch (UTC)"))->text(1), QStringLiteral("2026-03-20T10:00:00Z"));
    QCOMPARE(findRow(tree, QStringLiteral("RAAN"))->text(1), QStringLiteral("131 deg"));
    QCOMPARE(findRow(tree, QStringLiteral("Pixel"))->text(1), QStringLiteral("9 µm"));
    QCOMPARE(findRow(tree, QStringLiteral("Min torque"))->text(1), QStringLiteral("1e-07 N·m"));
    QVERIFY(log_.errorLines.isEmpty());
    auto* fileLabel = w->findChild<QLabel*>(QStringLiteral("fileLabel"));
    QVERIFY(fileLabel->text().endsWith(QStringLiteral("sample.json")));
  }

  void openDemoMission() {
    const QString demo = test::demoMissionPath();
    if (demo.isEmpty()) QSKIP("resources/missions/demo.json not in this tree yet");
    auto w = makeWindow();
    QVERIFY(w->openFile(demo));
    const auto& routes = w->document()->mission().routes;
    QVERIFY(!routes.empty());
    RouteTable* table = w->summaryPanel()->routeTable();
    QCOMPARE(table->topLevelItemCount(), int(routes.size()));
    for (int i = 0; i < table->topLevelItemCount(); ++i) {
      QCOMPARE(table->topLevelItem(i)->text(RouteTable::kIndex), QString::number(i));
      QCOMPARE(table->topLevelItem(i)->toolTip(0).section('\n', 0, 0), RouteTable::routeSummary(routes[i]));
      QVERIFY(table->topLevelItem(i)->text(RouteTable::kStart).endsWith(QStringLiteral(" s")));
    }
  }

  void malformedMissionKeepsOldAndReportsJsonPath() {
    const QString good = tmp_.filePath("good.json"), bad = tmp_.filePath("bad.json");
    test::writeMission(test::sampleMission(), good);
    test::writeText(bad, R"({"format": "vizir-scenario/1", "routes": [{"kind": "track", "start_s": "soon"}]})");
    auto w = makeWindow();
    QVERIFY(w->openFile(good));
    QVERIFY(!w->openFile(bad));
    QCOMPARE(log_.errorSummaries.size(), 1);
    QVERIFY(log_.errorSummaries.first().contains(QStringLiteral("bad.json")));
    QVERIFY(!log_.errorLines.isEmpty());
    const QString all = log_.errorLines.join('\n');
    QVERIFY2(all.contains(QStringLiteral("/routes/0/start_s")), qPrintable(all));
    QVERIFY2(all.contains(QStringLiteral("bad.json")), qPrintable(all));
    QCOMPARE(w->document()->path(), QFileInfo(good).absoluteFilePath());
    QCOMPARE(w->document()->mission().routes.size(), std::size_t(3));
    QCOMPARE(w->summaryPanel()->routeTable()->topLevelItem(2)->text(RouteTable::kName), QStringLiteral("river"));
    QCOMPARE(w->recentFiles()->files(), QStringList{QFileInfo(good).absoluteFilePath()});
  }

  void syntaxErrorIsReportedToo() {
    const QString bad = tmp_.filePath("broken.json");
    test::writeText(bad, "{ \"format\": ");
    auto w = makeWindow();
    QVERIFY(!w->openFile(bad));
    QVERIFY(log_.errorLines.join('\n').contains(QStringLiteral("broken.json")));
    QVERIFY(w->document()->path().isEmpty());
  }

  void titleShowsNameAndModifiedMarker() {
    const QString p = tmp_.filePath("orbit.json");
    test::writeMission(test::sampleMission(), p);
    auto w = makeWindow();
    QCOMPARE(w->windowTitle(), QStringLiteral("untitled[*] — Vizir"));
    QVERIFY(w->openFile(p));
    QCOMPARE(w->windowTitle(), QStringLiteral("orbit[*] — Vizir"));
    QVERIFY(!w->isWindowModified());
    Mission m = w->document()->mission();
    m.orbit.inclination_deg = 51.6;
    w->document()->undoStack()->push(new ReplaceMissionCommand(w->document(), m, QStringLiteral("inc")));
    QVERIFY(w->isWindowModified());
    QVERIFY(w->saveTo(tmp_.filePath("orbit2.json")));
    QCOMPARE(w->windowTitle(), QStringLiteral("orbit2[*] — Vizir"));
    QVERIFY(!w->isWindowModified());
    w->document()->undoStack()->undo();
    QVERIFY(w->isWindowModified());
    // closing a modified window asks; Cancel keeps it open
    auto* prompts = new test::RecordingPrompts(&log_);
    prompts->saveAnswer = UserPrompts::SaveChoice::Cancel;
    w->setPrompts(std::unique_ptr<UserPrompts>(prompts));
    w->show();
    QVERIFY(!w->close());
    QCOMPARE(log_.saveQuestions, 1);
    QVERIFY(w->isVisible());
  }

  void recentFilesMenuUpdatedAndCapped() {
    auto w = makeWindow();
    QVERIFY(!w->recentMenu()->isEnabled());
    QStringList paths;
    for (int i = 0; i < 10; ++i) {
      paths << tmp_.filePath(QStringLiteral("r%1.json").arg(i));
      test::writeMission(test::sampleMission(), paths.last());
      QVERIFY(w->openFile(paths.last()));
    }
    const QStringList shown = recentMenuTexts(w->recentMenu());
    QCOMPARE(shown.size(), 8);
    QCOMPARE(shown.first(), QFileInfo(paths.last()).absoluteFilePath());
    QVERIFY(w->recentMenu()->isEnabled());

    // an entry whose file is gone is removed when clicked, with a message
    QFile::remove(paths[5]);
    QAction* gone = nullptr;
    for (QAction* a : w->recentMenu()->actions())
      if (a->data().toString() == QFileInfo(paths[5]).absoluteFilePath()) gone = a;
    QVERIFY(gone);
    gone->trigger();
    QCOMPARE(log_.infos.size(), 1);
    QVERIFY(log_.infos.first().contains(QStringLiteral("r5.json")));
    QCOMPARE(recentMenuTexts(w->recentMenu()).size(), 7);
    QVERIFY(!w->recentFiles()->files().contains(QFileInfo(paths[5]).absoluteFilePath()));
    QCOMPARE(w->document()->path(), QFileInfo(paths.last()).absoluteFilePath());
  }

  void statusBarShowsMissionTime() {
    auto w = makeWindow();
    auto* t = w->findChild<QLabel*>(QStringLiteral("timeLabel"));
    QVERIFY(t);
    QCOMPARE(t->text(), QStringLiteral("t = — s"));
    w->setMissionTime(612.5);
    QCOMPARE(t->text(), QStringLiteral("t = 612.500 s"));
  }

  void layoutIsSavedAndRestored() {
    MainWindowOptions o;
    o.recoveryDir = tmp_.filePath("recovery");
    {
      MainWindow w(o);
      w.setPrompts(std::make_unique<test::RecordingPrompts>(&log_));
      w.show();
      auto* dock = w.findChild<QDockWidget*>(QStringLiteral("messagesDock"));
      QVERIFY(dock);
      QVERIFY(dock->isVisible());
      dock->hide();
      QVERIFY(w.close());
    }
    MainWindow w2(o);
    w2.show();
    QVERIFY(!w2.findChild<QDockWidget*>(QStringLiteral("messagesDock"))->isVisible());
  }
};

QTEST_MAIN(MainWindowTest)
#include "main_window_test.moc"
