#include "ui/timeline/time_source.hpp"

#include <algorithm>

namespace vizir::ui {

TimeSource::TimeSource(QObject* parent) : QObject(parent) {
  timer_.setInterval(kTick_ms);
  connect(&timer_, &QTimer::timeout, this, &TimeSource::tick);
}

void TimeSource::setTime(double t_s) {
  const double t = std::clamp(t_s, t0_s_, t1_s_);
  if (t == t_s_) return;
  t_s_ = t;
  emit timeChanged(t_s_);
}

void TimeSource::setSpan(double t0_s, double t1_s) {
  t0_s_ = t0_s;
  t1_s_ = std::max(t0_s, t1_s);
  emit spanChanged(t0_s_, t1_s_);
  setTime(t_s_);
}

void TimeSource::setSpeed(double factor) { speed_ = std::clamp(factor, 1.0, 1000.0); }

void TimeSource::play() {
  if (timer_.isActive()) return;
  if (t_s_ >= t1_s_) setTime(t0_s_);
  clock_.start();
  timer_.start();
  emit playingChanged(true);
}

void TimeSource::pause() {
  if (!timer_.isActive()) return;
  timer_.stop();
  emit playingChanged(false);
}

void TimeSource::tick() {
  const double dt = clock_.restart() * 1e-3 * speed_;
  setTime(t_s_ + dt);
  if (t_s_ >= t1_s_) pause();
}

}  // namespace vizir::ui
