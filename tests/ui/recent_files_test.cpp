// RecentFiles: newest first, no duplicates, capped at 8, persisted in QSettings.
#include <QTemporaryDir>
#include <QtTest>

#include "tests/ui/ui_test_support.hpp"
#include "ui/document/recent_files.hpp"

using namespace vizir::ui;

class RecentFilesTest : public QObject {
  Q_OBJECT
  QTemporaryDir tmp_;

 private slots:
  void initTestCase() { test::isolateSettings(tmp_); }
  void init() { RecentFiles().clear(); }

  void newestFirstWithoutDuplicates() {
    RecentFiles r;
    r.add(tmp_.filePath("a.json"));
    r.add(tmp_.filePath("b.json"));
    r.add(tmp_.filePath("a.json"));
    QCOMPARE(r.files(), (QStringList{tmp_.filePath("a.json"), tmp_.filePath("b.json")}));
  }

  void cappedAtEight() {
    RecentFiles r;
    for (int i = 0; i < 12; ++i) r.add(tmp_.filePath(QStringLiteral("m%1.json").arg(i)));
    QCOMPARE(r.files().size(), RecentFiles::kMaxEntries);
    QCOMPARE(r.files().first(), tmp_.filePath("m11.json"));
    QCOMPARE(r.files().last(), tmp_.filePath("m4.json"));
  }

  void persistsAcrossInstancesAndRemoves() {
    {
      RecentFiles r;
      r.add(tmp_.filePath("keep.json"));
      r.add(tmp_.filePath("gone.json"));
    }
    RecentFiles r2;
    QCOMPARE(r2.files().size(), 2);
    r2.remove(tmp_.filePath("gone.json"));
    QCOMPARE(r2.files(), QStringList{tmp_.filePath("keep.json")});
  }

  void relativePathsAreMadeAbsolute() {
    RecentFiles r;
    r.add(QStringLiteral("relative.json"));
    QVERIFY(QFileInfo(r.files().first()).isAbsolute());
  }
};

QTEST_GUILESS_MAIN(RecentFilesTest)
#include "recent_files_test.moc"
