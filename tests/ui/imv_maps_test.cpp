// The IMV maps dock: marching squares on a cone (iso-lines are circles of the level's radius),
// round levels and the percentile clip; the view computes the demo mission's map off the GUI
// thread at a route time and marks the guidance's pitch/roll in the right cell and pixel,
// invalid cells grey; a long computation reports progress to the GUI thread and is replaced by
// a new one, and the time moving within the tolerance does not recompute.
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>
#include <cmath>

#include "core/earth/constants.hpp"
#include "core/mission/mission_json.hpp"
#include "tests/ui/ui_test_support.hpp"
#include "ui/imv/imv_map_computer.hpp"
#include "ui/imv/imv_maps_view.hpp"
#include "ui/imv/marching_squares.hpp"
#include "ui/worker/mission_computation.hpp"

using namespace vizir;
using namespace vizir::ui;

class ImvMapsTest : public QObject {
  Q_OBJECT
  QTemporaryDir tmp_;
  ComputeResultPtr demo_;

 private slots:
  void initTestCase() {
    test::isolateSettings(tmp_);
    qRegisterMetaType<std::shared_ptr<const ImvMapGrid>>();
    demo_ = test::computeDemo();
    QVERIFY(demo_->errors.empty());
  }

  void marchingSquaresOnACone() {
    const int n = 41;
    const double cx = 20.0, cy = 17.0;
    std::vector<double> f;
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) f.push_back(std::hypot(i - cx, j - cy));
    for (double r : {5.3, 10.0, 14.7}) {
      const auto segs = marchingSquares(f, n, n, r);
      QVERIFY(!segs.empty());
      double worst = 0.0, length = 0.0;
      for (const IsoSegment& s : segs) {
        for (const GridPoint& p : {s.a, s.b}) worst = std::max(worst, std::abs(std::hypot(p.x - cx, p.y - cy) - r));
        length += std::hypot(s.b.x - s.a.x, s.b.y - s.a.y);
      }
      qInfo("cone, level %.1f: %zu segments, largest radius error %.4f cells, length %.3f (2 pi r %.3f)", r,
            segs.size(), worst, length, 2 * M_PI * r);
      QVERIFY(worst < 0.03);  // linear interpolation of a cone along cell edges
      QVERIFY(std::abs(length / (2 * M_PI * r) - 1.0) < 0.01);
    }
    // A level outside the field has no line; invalid corners drop their cells.
    QVERIFY(marchingSquares(f, n, n, 100.0).empty());
    std::vector<bool> valid(f.size(), true);
    for (int i = 0; i < n; ++i) valid[static_cast<size_t>(17) * n + i] = false;  // the centre row
    for (const IsoSegment& s : marchingSquares(f, n, n, 10.0, valid))
      QVERIFY(std::abs(s.a.y - 17.0) >= 1.0 - 1e-12 || std::abs(s.b.y - 17.0) >= 1.0 - 1e-12);
    // Saddle: corners 0 and 2 high, centre mean on the level's high side: two segments cutting
    // off corners 1 and 3.
    const auto saddle = marchingSquares({1.0, 0.0, 0.0, 1.0}, 2, 2, 0.4);
    QCOMPARE(saddle.size(), size_t(2));
    QCOMPARE(saddle[0].a.x, 0.6);  // on edge 0-1: 1 + 0.6 (0 - 1) = 0.4
    QCOMPARE(saddle[0].a.y, 0.0);
    QCOMPARE(saddle[1].a.x, 0.4);  // on edge 2-3: from 1 at (1, 1) to 0 at (0, 1)
    QCOMPARE(saddle[1].a.y, 1.0);
    QCOMPARE(saddle[1].b.x, 0.0);
    QCOMPARE(saddle[1].b.y, 0.6);  // on edge 3-0: from 0 at (0, 1) to 1 at (0, 0)
  }

  void levelsAndClip() {
    QCOMPARE(niceLevels(0.0, 1.0, 4), (std::vector<double>{0.2, 0.4, 0.6, 0.8}));
    QCOMPARE(niceLevels(-60.0, 60.0, 6), (std::vector<double>{-40.0, -20.0, 0.0, 20.0, 40.0}));
    QCOMPARE(niceLevels(-60.0, 60.0, 4), (std::vector<double>{-50.0, 0.0, 50.0}));
    QCOMPARE(niceLevels(0.0, 0.007, 6), (std::vector<double>{0.001, 0.002, 0.003, 0.004, 0.005, 0.006}));
    std::vector<double> v;
    for (int i = 1; i <= 100; ++i) v.push_back(i);
    v.push_back(1e6);  // one outlier
    v.push_back(std::nan(""));
    const ValueRange r = clippedRange(v, 0.95);
    QCOMPARE(r.lo, 6.0);   // nearest rank of 101 finite values
    QCOMPARE(r.hi, 96.0);
  }

  void viewMarksTheGuidanceAttitude() {
    ImvMapsView view;
    view.resize(560, 520);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    QSignalSpy computed(view.computer(), &ImvMapComputer::computed);
    view.setResult(demo_);
    view.setTime(575.0);  // route 0, the alignment track
    QVERIFY(computed.wait(20000));
    const auto grid = view.canvas()->grid();
    QVERIFY(grid);
    QCOMPARE(grid->n, 61);  // +-60 deg in steps of 2
    QCOMPARE(grid->t_s, 575.0);
    QCOMPARE(grid->law, MapLaw::Optimal);
    // The cross is the plan's sample at t.
    const RouteOutcome& o = demo_->routes[0];
    const GuidanceSample s = o.plan->sample(*o.guidance, 575.0);
    const double pitch = s.angles.pitch_rad * kRadToDeg, roll = s.angles.roll_rad * kRadToDeg;
    QVERIFY(view.canvas()->marker());
    QCOMPARE(view.canvas()->marker()->first, pitch);
    QCOMPARE(view.canvas()->marker()->second, roll);
    const QPointF m = view.canvas()->toPixel(pitch, roll);
    const auto cell = view.canvas()->cellAt(m);
    QVERIFY(cell);
    const ImvMapRow& r = grid->at(cell->first, cell->second);
    qInfo("t = 575 s: attitude pitch %.3f deg, roll %.3f deg in the cell of (%.0f, %.0f) at pixel (%.1f, %.1f)", pitch,
          roll, r.pitch_deg, r.roll_deg, m.x(), m.y());
    QVERIFY(std::abs(r.pitch_deg - pitch) <= 1.0 + 1e-9 && std::abs(r.roll_deg - roll) <= 1.0 + 1e-9);
    QVERIFY(r.valid);
    QVERIFY(view.canvas()->hoverText(m).startsWith(QStringLiteral("pitch %1°").arg(r.pitch_deg, 0, 'f', 2)));
    // The cell centre of a grid sample is where toPixel puts it, one cell a step.
    const QRectF pr = view.canvas()->plotRect();
    const QPointF c00 = view.canvas()->toPixel(-60.0, -60.0);
    QCOMPARE(c00, QPointF(pr.left() + pr.width() / 122.0, pr.bottom() - pr.width() / 122.0));
    // Pixels: the cross is white; the corner cell (-60, -60) misses the Earth and is grey.
    const QImage img = view.canvas()->grab().toImage();
    img.save(tmp_.filePath("imv_maps.png"));
    if (qEnvironmentVariableIsSet("VIZIR_SAVE_VIEWS")) view.grab().save(QStringLiteral("imv_maps_view.png"));
    const qreal dpr = img.devicePixelRatio();
    QCOMPARE(img.pixelColor((m * dpr).toPoint()), ImvMapCanvas::kMarker);
    QVERIFY(!grid->at(0, 0).valid);
    const QColor miss = img.pixelColor((c00 * dpr).toPoint());
    QVERIFY2(miss == ImvMapCanvas::kInvalid || miss == QColor(40, 40, 40), qPrintable(miss.name()));
    // Valid cells are coloured by the scale at their centres, but where an iso-line (or the
    // cross) passes within 2 px.
    const std::vector<double> values = grid->values(view.canvas()->quantity());
    QCOMPARE(view.canvas()->quantity(), ImvMapQuantity::Transverse);  // the default
    const double cell_px = pr.width() / 61.0;
    std::vector<IsoSegment> lines;
    for (double l : view.canvas()->levels())
      for (const IsoSegment& seg : marchingSquares(values, 61, 61, l, grid->valid())) lines.push_back(seg);
    auto clear = [&](double x, double y) {
      for (const IsoSegment& g : lines) {
        const double dx = g.b.x - g.a.x, dy = g.b.y - g.a.y, l2 = dx * dx + dy * dy;
        const double t = l2 > 0 ? std::clamp(((x - g.a.x) * dx + (y - g.a.y) * dy) / l2, 0.0, 1.0) : 0.0;
        if (std::hypot(x - g.a.x - t * dx, y - g.a.y - t * dy) * cell_px < 2.0) return false;
      }
      return true;
    };
    int checked = 0, exact = 0;
    for (int i = 0; i < 61; ++i)
      for (int j = 0; j < 61; ++j) {
        const QPointF c = view.canvas()->toPixel(grid->pitchOf(i), grid->rollOf(j));
        if (!grid->at(i, j).valid || !clear(j, i) || QLineF(c, m).length() < 12.0) continue;
        ++checked;
        // Within 2 of 255 a channel: the scaled image's nearest-pixel rounding.
        const QColor got = img.pixelColor((c * dpr).toPoint());
        const QColor want = view.canvas()->colourOf(values[static_cast<size_t>(i) * 61 + j]);
        const bool same = std::abs(got.red() - want.red()) <= 2 && std::abs(got.green() - want.green()) <= 2 &&
                          std::abs(got.blue() - want.blue()) <= 2;
        exact += same;
      }
    qInfo("%d of %d valid cells away from the iso-lines have their value's colour at the centre", exact, checked);
    QVERIFY(checked > 1000);
    QCOMPARE(exact, checked);
    // Both laws null the longitudinal residual at the edges (the rate is solved for it): zero
    // to rounding, drawn flat without iso-lines.
    view.quantityBox()->setCurrentIndex(view.quantityBox()->findData(static_cast<int>(ImvMapQuantity::Longitudinal)));
    QVERIFY(view.canvas()->levels().empty());
    QVERIFY(view.canvas()->isFlat());
    int invalid = 0;
    for (const ImvMapRow& q : grid->rows) invalid += q.valid ? 0 : 1;
    qInfo("demo at t = 575 s: %d of %zu cells miss the Earth; %zu contour levels, colours %.3g .. %.3g mm/s", invalid,
          grid->rows.size(), view.canvas()->levels().size(), view.canvas()->range().lo, view.canvas()->range().hi);
    // Between routes there is no cross.
    view.setTime(650.0);
    QVERIFY(!view.canvas()->marker());
  }

  void longComputationIsReplaced() {
    ImvMapComputer computer;
    QSignalSpy computed(&computer, &ImvMapComputer::computed);
    QSignalSpy progressed(&computer, &ImvMapComputer::progressed);
    ImvMapOptions longMap;
    longMap.grid_deg = 89.0;
    longMap.step_deg = 0.25;  // 713 x 713 points: seconds
    longMap.t_s = 575.0;
    // The first progress report reaches the GUI thread while the job runs (the event loop was
    // free to deliver it); from there a new request replaces the job. The long job's end is
    // posted after its reports, so it arrives superseded whatever the machine's speed.
    quint64 g2 = 0;
    bool busyAtFirstReport = false;
    ImvMapOptions shortMap = longMap;
    shortMap.grid_deg = 10.0;
    shortMap.step_deg = 1.0;
    connect(&computer, &ImvMapComputer::progressed, this, [&] {
      if (g2) return;
      busyAtFirstReport = computer.isBusy();
      g2 = computer.request(demo_, shortMap);
    });
    const quint64 g1 = computer.request(demo_, longMap);
    QVERIFY(computed.wait(60000));
    QVERIFY(busyAtFirstReport);
    QVERIFY(progressed.count() >= 1);
    QCOMPARE(progressed[0][0].value<quint64>(), g1);
    QVERIFY(g2 > g1);
    QCOMPARE(computed.count(), 1);
    QCOMPARE(computed[0][0].value<quint64>(), g2);
    QCOMPARE(computed[0][1].value<std::shared_ptr<const ImvMapGrid>>()->n, 21);
    // The long job noticed its flag and its thread ended; it delivered nothing.
    QTRY_COMPARE_WITH_TIMEOUT(computer.runningJobs(), 0, 10000);
    QTest::qWait(50);
    QCOMPARE(computed.count(), 1);
    QVERIFY(!computer.isBusy());
  }

  void viewRecomputesBeyondTheTolerance() {
    ImvMapsView view;
    view.resize(480, 420);
    view.gridBox()->setValue(20.0);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    QSignalSpy computed(view.computer(), &ImvMapComputer::computed);
    view.setResult(demo_);
    view.setTime(740.0);
    QVERIFY(computed.wait(20000));
    const quint64 first = view.computer()->latest();
    view.setTime(740.0 + 0.5 * ImvMapsView::kRetime_s);  // within the tolerance: the cross moves only
    QTest::qWait(2 * ImvMapsView::kDebounce_ms);
    QCOMPARE(view.computer()->latest(), first);
    // Several jumps in quick succession: one computation after the debounce, at the last time.
    view.setTime(900.0);
    view.setTime(920.0);
    view.setTime(950.0);
    QVERIFY(computed.wait(20000));
    QCOMPARE(view.computer()->latest(), first + 1);
    QCOMPARE(view.canvas()->grid()->t_s, 950.0);
    // The law control recomputes too.
    view.lawBox()->setCurrentIndex(view.lawBox()->findData(static_cast<int>(MapLaw::Alignment)));
    QVERIFY(computed.wait(20000));
    QCOMPARE(view.canvas()->grid()->law, MapLaw::Alignment);
  }
};

QTEST_MAIN(ImvMapsTest)
#include "imv_maps_test.moc"
