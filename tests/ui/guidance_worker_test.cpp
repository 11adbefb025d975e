// The computation worker: results of the demo mission arrive by queued signal with guidance for
// every route; the event loop keeps running (a 10 ms timer never waits > 100 ms) while the
// worker computes; cancel stops a computation; edits are debounced into one computation; a
// route out of reach is an error naming the route, the others still computed; destroying the
// controller mid-computation aborts and waits.
#include <QElapsedTimer>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>
#include <memory>

#include "core/mission/mission_json.hpp"
#include "tests/ui/ui_test_support.hpp"
#include "ui/document/mission_document.hpp"
#include "ui/document/replace_mission_command.hpp"
#include "ui/worker/compute_controller.hpp"

using namespace vizir;
using namespace vizir::ui;

namespace {

Mission demo() { return loadMission(test::demoMissionPath().toStdString()); }

/// The demo with long track routes added: a computation of a second or more.
Mission longMission() {
  Mission m = demo();
  for (int k = 0; k < 24; ++k) {
    RouteSpec r = m.routes[0];
    r.name = "long " + std::to_string(k);
    r.start_s = 1000.0 + 400.0 * k;
    r.duration_s = 390.0;
    r.start_roll_deg = 5.0 * (k % 6) - 10.0;
    m.routes.push_back(r);
  }
  return m;
}

void setMission(MissionDocument& doc, const Mission& m) {
  doc.undoStack()->push(new ReplaceMissionCommand(&doc, m, QStringLiteral("test")));
}

}  // namespace

class GuidanceWorkerTest : public QObject {
  Q_OBJECT
  QTemporaryDir tmp_;

 private slots:
  void initTestCase() { test::isolateSettings(tmp_); }

  void computesDemoOffTheGuiThread() {
    MissionDocument doc;
    ComputeController c(&doc);
    c.setAutoCompute(false);
    setMission(doc, demo());
    QSignalSpy results(&c, &ComputeController::resultChanged);
    QSignalSpy busy(&c, &ComputeController::busyChanged);
    c.compute();
    QVERIFY(c.isBusy());
    QVERIFY(!c.result());  // nothing yet: the GUI thread returned at once
    QVERIFY(results.wait(60000));
    QVERIFY(!c.isBusy());
    const ComputeResultPtr r = c.result();
    QCOMPARE(r->routes.size(), size_t(3));
    for (const RouteOutcome& o : r->routes) {
      QVERIFY2(o.error.empty(), o.error.c_str());
      QVERIFY(o.plan && o.guidance);
      QCOMPARE(o.ground.size(), size_t(1));  // one imaging stretch each
      QVERIFY(o.ground[0].trace.size() > 10);
      QCOMPARE(o.ground[0].arrays.size(), size_t(3));
    }
    QCOMPARE(r->routes[1].t0_s, 700.0);
    QVERIFY(r->environment);
    QVERIFY(r->ground_track.size() > 50);
    QVERIFY(r->span_t0_s <= 535.0 && r->span_t1_s >= 980.0);
    // The orthodromic route's trace runs from its first point to its second (1 km).
    const auto& tr = r->routes[1].ground[0].trace;
    QVERIFY(std::abs(tr.front().lat_deg - 43.5) < 0.01 && std::abs(tr.front().lon_deg - 8.4) < 0.01);
    QCOMPARE(busy.size(), 2);
  }

  void eventLoopNeverStalls() {
    MissionDocument doc;
    ComputeController c(&doc);
    c.setAutoCompute(false);
    setMission(doc, longMission());
    QSignalSpy results(&c, &ComputeController::resultChanged);
    QElapsedTimer clock, total;
    qint64 last = 0, maxGap = 0;
    int ticks = 0;
    QTimer timer;
    timer.setInterval(10);
    connect(&timer, &QTimer::timeout, [&] {
      const qint64 now = clock.elapsed();
      maxGap = std::max(maxGap, now - last);
      last = now;
      ++ticks;
    });
    clock.start();
    total.start();
    timer.start();
    c.compute();
    QVERIFY(results.wait(120000));
    timer.stop();
    const qint64 ms = total.elapsed();
    qInfo("computation %lld ms, %d ticks, longest gap between 10 ms ticks %lld ms", ms, ticks, maxGap);
    QVERIFY2(ms > 200, "the computation must be long enough to measure anything");
    QVERIFY2(maxGap < 100, qPrintable(QStringLiteral("event loop stalled %1 ms").arg(maxGap)));
    QCOMPARE(c.result()->routes.size(), size_t(27));
  }

  void cancelStopsTheComputation() {
    MissionDocument doc;
    ComputeController c(&doc);
    c.setAutoCompute(false);
    setMission(doc, longMission());
    QSignalSpy results(&c, &ComputeController::resultChanged);
    QSignalSpy messages(&c, &ComputeController::message);
    QSignalSpy busy(&c, &ComputeController::busyChanged);
    c.compute();
    QTest::qWait(50);
    QVERIFY(c.isBusy());
    c.cancel();
    QTRY_VERIFY_WITH_TIMEOUT(!c.isBusy(), 30000);
    QTest::qWait(200);
    QCOMPARE(results.size(), 0);
    QVERIFY(!c.result());
    QCOMPARE(messages.last().first().toString(), QStringLiteral("Computation cancelled"));
    // Cancelling before the worker even took the job.
    c.compute();
    c.cancel();
    QTRY_VERIFY_WITH_TIMEOUT(!c.isBusy(), 30000);
    QCOMPARE(results.size(), 0);
    // And the worker still computes afterwards.
    setMission(doc, demo());
    c.compute();
    QVERIFY(results.wait(60000));
    QCOMPARE(c.result()->routes.size(), size_t(3));
  }

  void editsAreDebounced() {
    MissionDocument doc;
    ComputeController c(&doc);
    QSignalSpy results(&c, &ComputeController::resultChanged);
    Mission m = demo();
    QElapsedTimer t;
    t.start();
    for (int i = 0; i < 5; ++i) {
      m.routes[2].start_roll_deg = 10.0 + i;
      setMission(doc, m);
      QTest::qWait(20);
    }
    QVERIFY(!c.isBusy());  // still inside the debounce interval
    QVERIFY(results.wait(60000));
    QVERIFY(t.elapsed() >= ComputeController::kDebounce_ms);
    QTest::qWait(ComputeController::kDebounce_ms + 200);
    QCOMPARE(results.size(), 1);
    QCOMPARE(c.result()->mission.routes[2].start_roll_deg, 14.0);
  }

  void routeOutOfReachIsAnErrorNamingIt() {
    MissionDocument doc;
    ComputeController c(&doc);
    c.setAutoCompute(false);
    Mission m = demo();
    m.routes[1].points_deg = {{-43.5, -30.0}, {-47.4, -31.1}};  // the other side of the Earth
    setMission(doc, m);
    QSignalSpy messages(&c, &ComputeController::message);
    QSignalSpy results(&c, &ComputeController::resultChanged);
    c.compute();
    QVERIFY(results.wait(60000));
    const ComputeResultPtr r = c.result();
    QVERIFY(!r->routes[1].guidance);
    QVERIFY2(QString::fromStdString(r->routes[1].error).startsWith(QStringLiteral("/routes/1 ('orthodromic')")),
             r->routes[1].error.c_str());
    QVERIFY(r->routes[0].guidance && r->routes[2].guidance);
    QCOMPARE(r->errors.size(), size_t(1));
    bool logged = false;
    for (const auto& args : messages) logged |= args.first().toString().contains(QStringLiteral("/routes/1"));
    QVERIFY(logged);
  }

  void anInvalidRouteIsMarkedTheOthersStayComputed() {
    MissionDocument doc;
    ComputeController c(&doc);
    c.setAutoCompute(false);
    Mission m = demo();
    m.routes[1].points_deg.resize(1);
    setMission(doc, m);
    QSignalSpy results(&c, &ComputeController::resultChanged);
    c.compute();
    QVERIFY(results.wait(60000));
    const auto expected = validateMission(m, "mission");
    QVERIFY(!expected.empty());
    // Issue 14: an unfinished route (one point) is marked with the validator's message; the
    // others, the ground track and the span stay.
    const ComputeResultPtr r = c.result();
    QCOMPARE(std::vector<std::string>(r->errors.begin(), r->errors.begin() + expected.size()), expected);
    QCOMPARE(r->routes.size(), m.routes.size());
    QVERIFY(!r->routes[1].guidance);
    QVERIFY2(QString::fromStdString(r->routes[1].error).startsWith(QStringLiteral("/routes/1/points_deg: ")),
             r->routes[1].error.c_str());
    QVERIFY(r->routes[0].guidance && r->routes[0].simulation && r->routes[2].guidance && r->routes[2].simulation);
    QVERIFY(r->ground_track.size() > 10 && r->span_t0_s < m.routes[0].start_s && r->span_t1_s > m.routes[2].start_s);
  }

  void destructionAbortsAndWaits() {
    MissionDocument doc;
    auto c = std::make_unique<ComputeController>(&doc);
    c->setAutoCompute(false);
    setMission(doc, longMission());
    c->compute();
    QTest::qWait(30);
    QElapsedTimer t;
    t.start();
    c.reset();
    qInfo("destroyed mid-computation in %lld ms", t.elapsed());
    QVERIFY(t.elapsed() < 5000);
  }
};

QTEST_MAIN(GuidanceWorkerTest)
#include "guidance_worker_test.moc"
