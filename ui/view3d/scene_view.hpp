// The interactive 3D view: the Qt 3D scene of ui/render rendered offscreen by the
// same SceneRenderer as `vizir-cli render` (so the window and the batch frames show one
// picture), following the window's time. A frame is sampled on a worker thread (SceneSource),
// rendered on the GUI thread, then painted; while one frame is in flight newer times coalesce,
// so playback drops frames instead of queueing them. With telemetry loaded and "beside
// telemetry" on, two scenes side by side: telemetry-driven (left) and simulation-driven (right),
// one camera. Mouse: drag turns the camera (azimuth, elevation), the wheel zooms (distance, or
// the field of view in the sensor view), double-click resets the view.
// Needs OpenGL: on a platform without it (Qt's `offscreen`), the view says so and stays idle.
#pragma once

#include <QElapsedTimer>
#include <QFutureWatcher>
#include <QImage>
#include <QWidget>
#include <memory>

#include "ui/render/camera_setup.hpp"
#include "ui/view3d/scene_source.hpp"

class QCheckBox;
class QComboBox;
class QLabel;

namespace vizir::render {
class SceneRenderer;
}

namespace vizir::ui {

class SceneView : public QWidget {
  Q_OBJECT

 public:
  explicit SceneView(QWidget* parent = nullptr);
  ~SceneView() override;

  /// False on a platform without OpenGL (the view shows why).
  bool openGlAvailable() const { return gl_; }
  const ViewSpec& viewSettings() const { return view_; }
  void setViewSettings(const ViewSpec& view);
  render::SceneDrive drive() const;
  bool sideBySide() const;
  /// The last frame shown (both panes composed), for tests and screenshots.
  const QImage& image() const { return image_; }
  int framesShown() const { return frames_; }
  /// The last frame shown was drawn with the Earth's images (a new renderer's first ones may
  /// not be: the view then draws again by itself).
  bool complete() const { return complete_; }
  /// Batch use: draws the current time `frames` times (running the event loop) until the last
  /// frame is complete, at most timeout_ms. False without OpenGL or on time-out.
  bool waitForCompleteFrames(int frames, int timeout_ms);
  double time_s() const { return t_s_; }
  QString error() const { return error_; }
  /// Height of the control bar above the image.
  int barHeight() const;
  /// Frames per second over the last second of rendering (0 before).
  double framesPerSecond() const { return fps_; }

 public slots:
  void setResult(const vizir::ui::ComputeResultPtr& result);
  void setTime(double t_s);
  void setTelemetry(std::shared_ptr<const vizir::TelemetryReplay> replay);
  void setDrive(vizir::render::SceneDrive drive);
  void setSideBySide(bool on);

 signals:
  void frameShown();
  void viewSettingsChanged();

 protected:
  void paintEvent(QPaintEvent*) override;
  void resizeEvent(QResizeEvent*) override;
  void showEvent(QShowEvent*) override;
  void mousePressEvent(QMouseEvent*) override;
  void mouseMoveEvent(QMouseEvent*) override;
  void mouseDoubleClickEvent(QMouseEvent*) override;
  void wheelEvent(QWheelEvent*) override;

 private:
  void requestFrame();
  void frameBuilt();
  void renderPane(int pane);
  void showFrame();
  QSize paneSize() const;
  QRect imageRect() const;

  bool gl_ = false;
  std::unique_ptr<render::SceneRenderer> renderer_;
  std::shared_ptr<const SceneSource> source_;
  ComputeResultPtr pendingResult_;
  quint64 resultGeneration_ = 0, inflightGeneration_ = 0;  ///< the source is made from it with the next frame
  std::shared_ptr<const TelemetryReplay> telemetry_;
  ViewSpec view_;
  double t_s_ = 0.0;
  bool busy_ = false, dirty_ = false, complete_ = false;
  QFutureWatcher<SceneFrame> watcher_;
  SceneFrame frame_;
  QImage panes_[2];
  QImage image_;
  QString error_;  ///< the last sampling problem (shown instead of a frame)
  QPoint lastMouse_;
  int frames_ = 0;
  double fps_ = 0.0;
  int fpsFrames_ = 0;
  QElapsedTimer fpsClock_;
  QWidget* bar_ = nullptr;
  QComboBox* viewBox_ = nullptr;
  QComboBox* driveBox_ = nullptr;
  QCheckBox* besideBox_ = nullptr;
  QLabel* fpsLabel_ = nullptr;
};

}  // namespace vizir::ui
