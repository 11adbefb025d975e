#include "ui/view3d/scene_view.hpp"

#include <QCheckBox>
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QMouseEvent>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QPainter>
#include <QVBoxLayout>
#include <QWheelEvent>
#include <QtConcurrent/QtConcurrentRun>
#include <algorithm>
#include <cmath>

#include "core/mission/mission_names.hpp"
#include "ui/render/overlay.hpp"
#include "ui/render/scene_renderer.hpp"

namespace vizir::ui {
namespace {

constexpr ViewKind kViews[] = {ViewKind::Orbit, ViewKind::Chase, ViewKind::Sensor, ViewKind::Free};

Eigen::Vector3d eigen(const std::array<double, 3>& v) { return {v[0], v[1], v[2]}; }
std::array<double, 3> array(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

SceneView::SceneView(QWidget* parent) : QWidget(parent), gl_(render::openGlAvailable()) {
  setObjectName(QStringLiteral("sceneView"));
  setMinimumSize(320, 200);
  bar_ = new QWidget(this);
  auto* row = new QHBoxLayout(bar_);
  row->setContentsMargins(4, 2, 4, 2);
  viewBox_ = new QComboBox(bar_);
  viewBox_->setObjectName(QStringLiteral("viewKindBox"));
  for (ViewKind k : kViews) viewBox_->addItem(tr(toString(k)));
  viewBox_->setToolTip(tr("Camera: Earth-centred orbit, chase behind the satellite, through the "
                          "sensor, or free (stays where you put it)"));
  driveBox_ = new QComboBox(bar_);
  driveBox_->setObjectName(QStringLiteral("driveBox"));
  driveBox_->addItems({tr("guidance"), tr("closed loop")});
  driveBox_->setToolTip(tr("The attitude shown: the guidance law's, or the simulated closed loop's"));
  besideBox_ = new QCheckBox(tr("beside telemetry"), bar_);
  besideBox_->setObjectName(QStringLiteral("besideTelemetryBox"));
  besideBox_->setToolTip(tr("Two scenes: telemetry-driven (left) and simulation-driven (right)"));
  besideBox_->setEnabled(false);
  fpsLabel_ = new QLabel(bar_);
  fpsLabel_->setObjectName(QStringLiteral("fpsLabel"));
  row->addWidget(new QLabel(tr("View"), bar_));
  row->addWidget(viewBox_);
  row->addWidget(new QLabel(tr("Attitude"), bar_));
  row->addWidget(driveBox_);
  row->addWidget(besideBox_);
  row->addStretch(1);
  row->addWidget(fpsLabel_);
  auto* column = new QVBoxLayout(this);
  column->setContentsMargins(0, 0, 0, 0);
  column->addWidget(bar_);
  column->addStretch(1);

  connect(viewBox_, qOverload<int>(&QComboBox::activated), this, [this](int i) {
    ViewSpec v = defaultViewSpec(kViews[i]);
    if (v.kind == ViewKind::Free && !frame_.main.orbit_eci_m.empty()) {
      const render::CameraSetup c = render::cameraFor(view_, frame_.main);  // start where we are
      v.free_eye_eci_m = array(c.eye_m);
      v.free_centre_eci_m = array(c.centre_m);
      v.free_up_eci = array(c.up);
      v.fov_deg = c.fov_deg;
    }
    setViewSettings(v);
  });
  connect(driveBox_, qOverload<int>(&QComboBox::activated), this, [this] { requestFrame(); });
  connect(besideBox_, &QCheckBox::toggled, this, [this] { requestFrame(); });
  connect(&watcher_, &QFutureWatcher<SceneFrame>::finished, this, &SceneView::frameBuilt);
  if (!gl_) fpsLabel_->setText(tr("no OpenGL on this platform"));
}

SceneView::~SceneView() {
  watcher_.waitForFinished();
  renderer_.reset();  // before the members its pending capture's callback uses
}

render::SceneDrive SceneView::drive() const {
  return driveBox_->currentIndex() == 1 ? render::SceneDrive::Simulation : render::SceneDrive::Guidance;
}

void SceneView::setDrive(render::SceneDrive d) {
  driveBox_->setCurrentIndex(d == render::SceneDrive::Simulation ? 1 : 0);
  requestFrame();
}

bool SceneView::sideBySide() const { return telemetry_ && besideBox_->isChecked(); }

void SceneView::setSideBySide(bool on) { besideBox_->setChecked(on); }

void SceneView::setViewSettings(const ViewSpec& view) {
  view_ = view;
  viewBox_->setCurrentIndex(int(std::find(std::begin(kViews), std::end(kViews), view.kind) -
                                std::begin(kViews)));
  emit viewSettingsChanged();
  requestFrame();
}

bool SceneView::waitForCompleteFrames(int frames, int timeout_ms) {
  if (!gl_) return false;
  QElapsedTimer clock;
  clock.start();
  const int start = frames_;
  int seen = start;
  setTime(t_s_);
  while ((frames_ - start < frames || !complete_) && clock.elapsed() < timeout_ms) {
    QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    if (frames_ != seen) {
      seen = frames_;
      setTime(t_s_);  // another frame of the same time
    }
  }
  return frames_ - start >= frames && complete_;
}

void SceneView::setResult(const ComputeResultPtr& result) {
  // Building the source samples the routes' ground lines: small, but not GUI-thread work either;
  // it is part of the next frame's job.
  source_.reset();
  pendingResult_ = result;
  ++resultGeneration_;
  requestFrame();
}

void SceneView::setTime(double t_s) {
  t_s_ = t_s;
  requestFrame();
}

void SceneView::setTelemetry(std::shared_ptr<const TelemetryReplay> replay) {
  const bool fresh = replay && replay != telemetry_;  // a new file (not new discrepancies)
  telemetry_ = std::move(replay);
  besideBox_->setEnabled(telemetry_ != nullptr);
  if (fresh) {  // telemetry beside what the simulation expected; the user's choice after that
    besideBox_->setChecked(true);
    driveBox_->setCurrentIndex(1);
  }
  requestFrame();
}

QSize SceneView::paneSize() const {
  const QRect r = imageRect();
  const int w = sideBySide() ? std::max(16, r.width() / 2) : std::max(16, r.width());
  return {w, std::max(16, r.height())};
}

int SceneView::barHeight() const { return bar_->sizeHint().height(); }

QRect SceneView::imageRect() const {
  const int top = barHeight();
  return QRect(0, top, width(), std::max(1, height() - top));
}

void SceneView::requestFrame() {
  if (!gl_ || !isVisible()) return;
  if (busy_) {  // the frame in flight finishes first; then the newest state is drawn
    dirty_ = true;
    return;
  }
  if (!source_ && !pendingResult_) return;
  busy_ = true;
  dirty_ = false;
  inflightGeneration_ = resultGeneration_;
  const double t = t_s_;
  const render::SceneDrive d = drive();
  const auto telemetry = sideBySide() ? telemetry_ : nullptr;
  auto source = source_;
  const ComputeResultPtr result = source ? nullptr : pendingResult_;
  watcher_.setFuture(QtConcurrent::run([source, result, t, d, telemetry]() mutable {
    SceneFrame f;
    try {  // results it cannot sample: said in the view
      if (!source) source = SceneSource::make(result);
      if (source) f = source->frameAt(std::clamp(t, source->t0_s(), source->t1_s()), d, telemetry);
    } catch (const std::exception& e) {
      f = SceneFrame{};
      f.error = e.what();
    }
    f.source = source;
    return f;
  }));
}

void SceneView::frameBuilt() {
  frame_ = watcher_.result();
  const bool current = inflightGeneration_ == resultGeneration_;
  if (current && !source_ && frame_.source) {
    source_ = frame_.source;
    pendingResult_.reset();
  }
  if (!frame_.source || !frame_.error.empty() || !current) {  // nothing to show, or an old result's
    busy_ = false;
    if (current) {
      pendingResult_.reset();
      image_ = QImage();
      error_ = QString::fromStdString(frame_.error);
      update();
    }
    if (dirty_ || !current) requestFrame();
    return;
  }
  if (!renderer_) renderer_ = std::make_unique<render::SceneRenderer>(paneSize());  // on first use
  renderer_->resize(paneSize());
  renderPane(frame_.telemetry ? 0 : 1);
}

void SceneView::renderPane(int pane) {
  // Pane 0: telemetry (left, only side by side); pane 1: guidance or closed loop.
  const render::SceneState& scene = pane == 0 ? *frame_.telemetry : frame_.main;
  renderer_->renderAsync(scene, view_, [this, pane](QImage img) {
    render::SceneState& s = pane == 0 ? *frame_.telemetry : frame_.main;
    render::paintOverlay(img, s);
    panes_[pane] = std::move(img);
    if (pane == 0) renderPane(1);
    else showFrame();
  });
}

void SceneView::showFrame() {
  const bool two = frame_.telemetry.has_value();
  if (!two) {
    image_ = panes_[1];
  } else {
    image_ = QImage(panes_[0].width() + panes_[1].width(), panes_[1].height(), QImage::Format_RGB32);
    QPainter p(&image_);
    p.drawImage(0, 0, panes_[0]);
    p.drawImage(panes_[0].width(), 0, panes_[1]);
    p.setPen(QColor(200, 200, 200));
    p.drawLine(panes_[0].width(), 0, panes_[0].width(), image_.height());
  }
  error_.clear();
  ++frames_;
  ++fpsFrames_;
  if (!fpsClock_.isValid()) fpsClock_.start();
  if (fpsClock_.elapsed() >= 1000) {
    fps_ = fpsFrames_ * 1000.0 / fpsClock_.restart();
    fpsFrames_ = 0;
    fpsLabel_->setText(tr("%1 frames/s").arg(fps_, 0, 'f', 1));
  }
  // The frame of a renderer whose Earth images were still loading: draw again until they are in.
  complete_ = renderer_->texturesSettled();
  if (!complete_) dirty_ = true;
  update(imageRect());
  busy_ = false;
  emit frameShown();
  if (dirty_) requestFrame();
}

void SceneView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  const QRect r = imageRect();
  p.fillRect(r, QColor(2, 2, 8));
  if (!image_.isNull()) {
    p.drawImage(r.topLeft(), image_);
    return;
  }
  p.setPen(QColor(200, 200, 200));
  p.drawText(r, Qt::AlignCenter | Qt::TextWordWrap,
             !error_.isEmpty() ? error_ : gl_ ? tr("The 3D view appears once the mission is computed.")
                 : tr("No OpenGL on this platform: the 3D view needs a display (X11, Wayland) "
                      "or the project's osmesa platform (QT_QPA_PLATFORM=osmesa)."));
}

void SceneView::resizeEvent(QResizeEvent*) { requestFrame(); }

void SceneView::showEvent(QShowEvent*) { requestFrame(); }  // hidden, it kept the time only

void SceneView::mousePressEvent(QMouseEvent* e) { lastMouse_ = e->position().toPoint(); }

void SceneView::mouseMoveEvent(QMouseEvent* e) {
  if (!(e->buttons() & Qt::LeftButton)) return;
  const QPoint d = e->position().toPoint() - lastMouse_;
  lastMouse_ = e->position().toPoint();
  ViewSpec v = view_;
  if (v.kind == ViewKind::Free) {  // turn the eye about the centre
    const Eigen::Vector3d centre = eigen(v.free_centre_eci_m), back = eigen(v.free_eye_eci_m) - centre;
    const Eigen::Vector3d up = eigen(v.free_up_eci).normalized();
    const Eigen::Vector3d right = back.cross(up).normalized();
    const Eigen::Matrix3d turn =
        (Eigen::AngleAxisd(-d.x() * 0.005, up) * Eigen::AngleAxisd(d.y() * 0.005, right)).toRotationMatrix();
    v.free_eye_eci_m = array(centre + turn * back);
    v.free_up_eci = array(turn * up);
  } else if (v.kind != ViewKind::Sensor) {
    v.azimuth_deg = std::remainder(v.azimuth_deg - d.x() * 0.3, 360.0);
    v.elevation_deg = std::clamp(v.elevation_deg + d.y() * 0.3, -89.0, 89.0);
  } else {
    return;
  }
  setViewSettings(v);
}

void SceneView::mouseDoubleClickEvent(QMouseEvent*) { setViewSettings(defaultViewSpec(view_.kind)); }

void SceneView::wheelEvent(QWheelEvent* e) {
  const double f = std::pow(0.9, e->angleDelta().y() / 120.0);
  ViewSpec v = view_;
  switch (v.kind) {
    case ViewKind::Sensor: v.sensor_fov_deg = std::clamp(v.sensor_fov_deg * f, 0.05, 60.0); break;
    case ViewKind::Free:
      v.free_eye_eci_m = array(eigen(v.free_centre_eci_m) + (eigen(v.free_eye_eci_m) - eigen(v.free_centre_eci_m)) * f);
      break;
    case ViewKind::Orbit: v.distance_m = std::clamp(v.distance_m * f, 7.5e6, 3e8); break;
    case ViewKind::Chase: v.distance_m = std::clamp(v.distance_m * f, 1e4, 3e7); break;
  }
  setViewSettings(v);
  e->accept();
}

}  // namespace vizir::ui
