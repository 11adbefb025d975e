// The GUI tests draw text with the suite's own fonts (tests/fonts/test_fonts.cmake): Qt finds
// exactly the three DejaVu families of fonts-dejavu-core, the default and fixed fonts resolve to
// them, and their metrics are those of those files (a machine font taking their place would
// change the advance of a known string). Fails when run without FONTCONFIG_FILE (outside ctest).
#include <QApplication>
#include <QFontDatabase>
#include <QFontInfo>
#include <QFontMetrics>
#include <QtTest>

class FontsTest : public QObject {
  Q_OBJECT

 private slots:
  void onlyTheSuitesFonts() {
    QVERIFY2(qEnvironmentVariableIsSet("FONTCONFIG_FILE"), "run through ctest (FONTCONFIG_FILE unset)");
    QStringList families = QFontDatabase::families();
    families.sort();
    qInfo("families: %s", qPrintable(families.join(QStringLiteral(", "))));
    // The three families of the files, and the generic names Qt's fontconfig database adds.
    QCOMPARE(families, (QStringList{"DejaVu Sans", "DejaVu Sans Mono", "DejaVu Serif", "Monospace",
                                    "Sans Serif", "Serif"}));
    QCOMPARE(QFontInfo(QApplication::font()).family(), QStringLiteral("DejaVu Sans"));
    QCOMPARE(QFontInfo(QFontDatabase::systemFont(QFontDatabase::FixedFont)).family(),
             QStringLiteral("DejaVu Sans Mono"));
    // Names that machines alias to other fonts come to DejaVu here.
    for (const char* name : {"Helvetica", "Arial", "Liberation Sans", "FreeSans", "sans-serif"})
      QVERIFY2(QFontInfo(QFont(QString::fromLatin1(name))).family().startsWith(QStringLiteral("DejaVu")), name);
  }

  void metricsOfTheDejaVuFiles() {
    // DejaVu Sans at 100 px: advance widths from the font's hmtx table (units of 2048 per em):
    // 'W' 2025, 'i' 569 -> 98.9 and 27.8 px; a different font has different widths.
    QFont f(QStringLiteral("DejaVu Sans"));
    f.setPixelSize(100);
    f.setHintingPreference(QFont::PreferNoHinting);
    const QFontMetricsF m(f);
    QCOMPARE(qRound(m.horizontalAdvance(QLatin1Char('W')) * 10), 989);
    QCOMPARE(qRound(m.horizontalAdvance(QLatin1Char('i')) * 10), 278);
  }
};

QTEST_MAIN(FontsTest)
#include "fonts_test.moc"
