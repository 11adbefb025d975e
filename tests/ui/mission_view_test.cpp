// The 3D view's camera is part of the mission (doc/formats.md §2.10): opening a mission sets the
// SceneView's camera from its "view" section, a camera change through the SceneView API or a
// mouse drag lands in the document as one undo step per gesture, save and reload give the same
// view, undo restores the previous camera down to "no view section" (written without it).
// Also the view as the file gives it back (viewAsSaved) and vizir-cli render's --view rule (viewWithKind).
#include <QApplication>
#include <QMouseEvent>
#include <QTemporaryDir>
#include <QtTest>

#include "core/mission/mission_json.hpp"
#include "tests/ui/ui_test_support.hpp"
#include "ui/document/mission_document.hpp"
#include "ui/main_window/main_window.hpp"
#include "ui/view3d/scene_view.hpp"
#include "ui/view3d/view3d_feature.hpp"

using namespace vizir;
using namespace vizir::ui;

namespace {
bool same(const ViewSpec& a, const ViewSpec& b) {
  return viewAsSaved(a) == viewAsSaved(b);
}
void mouse(QWidget* w, QEvent::Type type, QPoint at, Qt::MouseButtons buttons) {
  QMouseEvent e(type, at, w->mapToGlobal(at), Qt::LeftButton, buttons, Qt::NoModifier);
  QApplication::sendEvent(w, &e);
}
}  // namespace

class MissionViewTest : public QObject {
  Q_OBJECT
  QTemporaryDir tmp_;
  test::RecordingPrompts::Log log_;
  std::unique_ptr<MainWindow> w_;

  SceneView* view() const { return w_->view3d()->view(); }
  MissionDocument* doc() const { return w_->document(); }

 private slots:
  void initTestCase() {
    test::isolateSettings(tmp_);
    MainWindowOptions o;
    o.persistLayout = false;
    o.autosave = false;
    w_ = std::make_unique<MainWindow>(o);
    w_->setPrompts(std::make_unique<test::RecordingPrompts>(&log_));
  }

  void conversionIsExactAndDefaultsAgree() {
    // The core defaults are the renderer's: ViewSpec{} and SceneView's chase distance.
    QVERIFY(same(defaultViewSpec(ViewKind::Orbit), ViewSpec{}));
    QCOMPARE(defaultViewSpec(ViewKind::Chase).distance_m, 2.5e6);
    ViewSpec free = defaultViewSpec(ViewKind::Free);
    free.free_eye_eci_m = {1.25e7, -2e6, 0.1 + 0.2};
    free.free_up_eci = {0.0, 0.6, 0.8};
    free.azimuth_deg = -12.5;
    QVERIFY(viewAsSaved(free) == free);
    // A view that is not free keeps no free camera (the file has no free_* keys for it).
    ViewSpec chase = free;
    chase.kind = ViewKind::Chase;
    QVERIFY(viewAsSaved(chase).free_eye_eci_m == defaultViewSpec(ViewKind::Chase).free_eye_eci_m);
  }

  void renderViewOptionKeepsTheMissionsCamera() {
    ViewSpec own = defaultViewSpec(ViewKind::Chase);
    own.distance_m = 1.2e6;
    own.azimuth_deg = 40.0;
    QVERIFY(same(*viewWithKind(own, ViewKind::Chase), own));  // same kind: kept
    QVERIFY(same(*viewWithKind(own, ViewKind::Orbit), ViewSpec{}));
    QVERIFY(!viewWithKind(own, ViewKind::Free));  // no free camera to use
    own.kind = ViewKind::Free;
    QVERIFY(same(*viewWithKind(own, ViewKind::Free), own));
  }

  void missionWithoutViewGivesTheDefaultCamera() {
    QVERIFY(w_->openFile(test::demoMissionPath()));
    QVERIFY(!doc()->mission().view);
    QVERIFY(same(view()->viewSettings(), ViewSpec{}));
    QVERIFY(!doc()->isModified());
  }

  void apiChangesOfOneGestureAreOneUndoStep() {
    const int before = doc()->undoStack()->count();
    ViewSpec v = view()->viewSettings();
    v.azimuth_deg = 30.0;
    view()->setViewSettings(v);
    v.azimuth_deg = 45.0;
    v.distance_m = 3e7;
    view()->setViewSettings(v);
    QCOMPARE(doc()->undoStack()->count(), before + 1);
    QVERIFY(doc()->mission().view);
    QCOMPARE(doc()->mission().view->azimuth_deg, 45.0);
    QCOMPARE(doc()->mission().view->distance_m, 3e7);
    QVERIFY(doc()->isModified());
  }

  void mouseDragIsOneUndoStep() {
    const int before = doc()->undoStack()->count();
    const double az0 = view()->viewSettings().azimuth_deg;
    const double el0 = view()->viewSettings().elevation_deg;
    mouse(view(), QEvent::MouseButtonPress, {100, 100}, Qt::LeftButton);
    mouse(view(), QEvent::MouseMove, {120, 100}, Qt::LeftButton);
    mouse(view(), QEvent::MouseMove, {140, 110}, Qt::LeftButton);
    mouse(view(), QEvent::MouseButtonRelease, {140, 110}, Qt::NoButton);
    QCOMPARE(doc()->undoStack()->count(), before + 1);  // a new gesture, merged moves
    // SceneView: azimuth -0.3 deg a pixel right, elevation +0.3 deg a pixel down.
    QCOMPARE(doc()->mission().view->azimuth_deg, az0 - 40 * 0.3);
    QCOMPARE(doc()->mission().view->elevation_deg, el0 + 10 * 0.3);
    QVERIFY(same(*doc()->mission().view, view()->viewSettings()));
  }

  void kindChangeIsItsOwnStepAndSavesAndReloads() {
    const int before = doc()->undoStack()->count();
    ViewSpec chase = defaultViewSpec(ViewKind::Chase);
    chase.elevation_deg = 55.0;
    view()->setViewSettings(chase);
    QCOMPARE(doc()->undoStack()->count(), before + 1);
    const QString path = tmp_.filePath("with_view.json");
    doc()->saveAs(path);
    QVERIFY(test::readAll(path).contains("\"view\""));
    // Another mission in between, then the saved one: the view comes back from the file.
    QVERIFY(w_->openFile(test::demoMissionPath()));
    QVERIFY(same(view()->viewSettings(), ViewSpec{}));
    QVERIFY(w_->openFile(path));
    QVERIFY(doc()->mission().view);
    QVERIFY(same(view()->viewSettings(), chase));
    QCOMPARE(view()->viewSettings().elevation_deg, 55.0);
    QCOMPARE(view()->viewSettings().distance_m, 2.5e6);
  }

  void undoRestoresThePreviousViews() {
    QVERIFY(w_->openFile(test::demoMissionPath()));
    ViewSpec v = view()->viewSettings();
    v.azimuth_deg = 10.0;
    view()->setViewSettings(v);
    const ViewSpec first = view()->viewSettings();
    w_->view3d()->beginViewGesture();
    v.azimuth_deg = 20.0;
    view()->setViewSettings(v);
    QCOMPARE(doc()->undoStack()->count(), 2);
    doc()->undoStack()->undo();
    QVERIFY(same(view()->viewSettings(), first));
    QCOMPARE(doc()->mission().view->azimuth_deg, 10.0);
    doc()->undoStack()->undo();  // back to the file: no view section, the default camera
    QVERIFY(!doc()->mission().view);
    QVERIFY(same(view()->viewSettings(), ViewSpec{}));
    QVERIFY(!doc()->isModified());
    QVERIFY(!QString::fromStdString(missionToJson(doc()->mission())).contains("\"view\""));
    doc()->undoStack()->redo();
    QCOMPARE(view()->viewSettings().azimuth_deg, 10.0);
  }

  void freeViewFromAFile() {
    QVERIFY(w_->openFile(QStringLiteral(VIZIR_SOURCE_DIR "/tests/data/valid/demo_free_view.json")));
    QCOMPARE(int(view()->viewSettings().kind), int(ViewKind::Free));
    QVERIFY(view()->viewSettings().free_eye_eci_m == (std::array<double, 3>{2.5e7, 1e6, -3e6}));
    QVERIFY(!doc()->isModified());
  }
};

QTEST_MAIN(MissionViewTest)
#include "mission_view_test.moc"
