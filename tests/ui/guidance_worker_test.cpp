// The computation worker: results of the demo mission arrive by queued signal with guidance for
// every route; the GUI thread runs its events while the worker computes; cancel stops a
// computation at its next progress call; edits are debounced into one computation; a route out
// of reach is an error naming the route, the others still computed; destroying the worker
// mid-computation aborts and waits. No durations are measured: the worker's progress reports
// (a direct connection, on the worker thread) wait for the GUI thread where a test needs an
// order of events, so every check holds however fast or busy the machine is.
#include <QSemaphore>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>
#include <algorithm>
#include <atomic>
#include <memory>
#include <vector>

#include "core/mission/mission_json.hpp"
#include "tests/ui/ui_test_support.hpp"
#include "ui/document/mission_document.hpp"
#include "ui/document/replace_mission_command.hpp"
#include "ui/worker/compute_controller.hpp"
#include "ui/worker/guidance_worker.hpp"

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

/// Counts a worker's signals as they are emitted (direct connections: on the worker thread).
struct WorkerLog {
  std::atomic<int> reports{0}, computed{0}, cancelled{0};
  explicit WorkerLog(GuidanceWorker& w) {
    QObject::connect(&w, &GuidanceWorker::progressed, &w, [this] { ++reports; }, Qt::DirectConnection);
    QObject::connect(&w, &GuidanceWorker::computed, &w, [this] { ++computed; }, Qt::DirectConnection);
    QObject::connect(&w, &GuidanceWorker::computationCancelled, &w, [this] { ++cancelled; },
                     Qt::DirectConnection);
  }
};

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

  void guiThreadRunsWhileTheWorkerComputes() {
    // At each of its first 5 progress reports the worker posts an event to the GUI thread and
    // waits until the GUI thread has run it. Were the computation on the GUI thread, or the GUI
    // thread blocked until it ends, the first wait would never end (60 s bound: a failure).
    GuidanceWorker w;
    QObject gui;  // lives on the GUI thread
    QSemaphore ran;
    std::atomic<int> gated{0}, timedOut{0}, onGuiThread{0};
    std::vector<double> fractions;  // as delivered to the GUI thread
    bool done = false;
    ComputeResultPtr result;
    connect(&w, &GuidanceWorker::progressed, &w, [&](quint64, double, const QString&) {
      if (QThread::currentThread() == gui.thread()) ++onGuiThread;
      if (gated >= 5) return;
      ++gated;
      QMetaObject::invokeMethod(&gui, [&] { ran.release(); }, Qt::QueuedConnection);
      if (!ran.tryAcquire(1, 60000)) ++timedOut;
    }, Qt::DirectConnection);
    connect(&w, &GuidanceWorker::progressed, &gui, [&](quint64, double f, const QString&) { fractions.push_back(f); });
    connect(&w, &GuidanceWorker::computed, &gui, [&](quint64, const ComputeResultPtr& r) {
      result = r;
      done = true;
    });
    w.request(longMission());
    QTRY_VERIFY_WITH_TIMEOUT(done, 120000);
    QCOMPARE(int(gated), 5);
    QCOMPARE(int(timedOut), 0);
    QCOMPARE(int(onGuiThread), 0);
    QCOMPARE(result->routes.size(), size_t(27));
    // Progress reached the GUI thread in order, before the result.
    QVERIFY(fractions.size() > 5);
    QVERIFY(std::is_sorted(fractions.begin(), fractions.end()));
    QVERIFY(fractions.back() <= 1.0);
  }

  void cancelTakesEffectAtTheNextProgressCall() {
    // The worker stops at its 3rd report until the GUI thread has cancelled: it must then end
    // with computationCancelled before any further report, and deliver no result.
    GuidanceWorker w;
    WorkerLog log(w);
    QSemaphore cancelled, reached;
    connect(&w, &GuidanceWorker::progressed, &w, [&] {
      if (log.reports == 3) {
        reached.release();
        cancelled.acquire();
      }
    }, Qt::DirectConnection);
    w.request(longMission());
    QVERIFY(reached.tryAcquire(1, 60000));
    w.cancel();
    cancelled.release();
    QTRY_COMPARE_WITH_TIMEOUT(int(log.cancelled), 1, 60000);
    QCOMPARE(int(log.reports), 3);
    QCOMPARE(int(log.computed), 0);
    // And the same worker computes the next request to the end.
    w.request(demo());
    QTRY_COMPARE_WITH_TIMEOUT(int(log.computed), 1, 60000);
  }

  void cancelStopsTheComputation() {
    MissionDocument doc;
    ComputeController c(&doc);
    c.setAutoCompute(false);
    setMission(doc, longMission());
    QSignalSpy results(&c, &ComputeController::resultChanged);
    QSignalSpy messages(&c, &ComputeController::message);
    QSignalSpy busy(&c, &ComputeController::busyChanged);
    // Cancel from the first progress report the GUI thread receives: the computation is under way.
    bool cancelled = false;
    connect(&c, &ComputeController::progressed, this, [&] {
      if (cancelled) return;
      cancelled = true;
      QVERIFY(c.isBusy());
      c.cancel();
    });
    c.compute();
    QTRY_VERIFY_WITH_TIMEOUT(cancelled, 60000);
    QTRY_VERIFY_WITH_TIMEOUT(!c.isBusy(), 30000);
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
    QSignalSpy busy(&c, &ComputeController::busyChanged);
    Mission m = demo();
    // Five edits before the event loop runs: none starts a computation by itself...
    for (int i = 0; i < 5; ++i) {
      m.routes[2].start_roll_deg = 10.0 + i;
      setMission(doc, m);
      QVERIFY(!c.isBusy());
    }
    // ...and the debounce turns them into ONE computation, of the last state.
    QVERIFY(results.wait(60000));
    QCOMPARE(results.size(), 1);
    QCOMPARE(c.result()->mission.routes[2].start_roll_deg, 14.0);
    QCOMPARE(busy.size(), 2);  // busy once, idle once
    // Nothing else was pending: no further computation comes (a late one could only be a bug).
    QTest::qWait(2 * ComputeController::kDebounce_ms);
    QCOMPARE(results.size(), 1);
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
    // An unfinished route (one point) is marked with the validator's message; the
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
    // A full run of the long mission gives this many progress reports...
    int full = 0;
    {
      GuidanceWorker w;
      WorkerLog log(w);
      w.request(longMission());
      QTRY_COMPARE_WITH_TIMEOUT(int(log.computed), 1, 120000);
      full = log.reports;
    }
    // ...destroyed right after its first report, the worker gives up at its next progress call
    // (the destructor raises the flag, then waits for the thread): the destructor returns, no
    // result comes and the reports stop far short of a full run.
    auto w = std::make_unique<GuidanceWorker>();
    WorkerLog log(*w);
    QSemaphore reached, go;
    connect(w.get(), &GuidanceWorker::progressed, w.get(), [&] {
      if (log.reports == 1) {
        reached.release();
        go.acquire();
      }
    }, Qt::DirectConnection);
    w->request(longMission());
    QVERIFY(reached.tryAcquire(1, 60000));
    go.release();
    w.reset();
    qInfo("full run %d progress reports; destroyed after %d", full, int(log.reports));
    QVERIFY(full > 20);
    QVERIFY(log.reports < full);
    QCOMPARE(int(log.computed), 0);
  }
};

QTEST_MAIN(GuidanceWorkerTest)
#include "guidance_worker_test.moc"
