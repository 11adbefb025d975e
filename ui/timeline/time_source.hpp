// The one current time every view follows (map, plots, IMV view, status bar): seconds from the
// mission epoch, inside a span; playback advances it at a speed (x1 .. x1000) by wall clock.
#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

namespace vizir::ui {

class TimeSource : public QObject {
  Q_OBJECT

 public:
  static constexpr int kTick_ms = 20;  // 50 Hz: the 3D view can show 30 frames/s

  explicit TimeSource(QObject* parent = nullptr);

  double time_s() const { return t_s_; }
  double start_s() const { return t0_s_; }
  double end_s() const { return t1_s_; }
  double speed() const { return speed_; }
  bool isPlaying() const { return timer_.isActive(); }

 public slots:
  /// Clamped to the span.
  void setTime(double t_s);
  /// The span the time may take; the time is clamped into it.
  void setSpan(double t0_s, double t1_s);
  void setSpeed(double factor);
  void play();
  void pause();

 signals:
  void timeChanged(double t_s);
  void spanChanged(double t0_s, double t1_s);
  void playingChanged(bool playing);

 private:
  void tick();

  double t_s_ = 0.0, t0_s_ = 0.0, t1_s_ = 6000.0;
  double speed_ = 1.0;
  QTimer timer_;
  QElapsedTimer clock_;
};

}  // namespace vizir::ui
