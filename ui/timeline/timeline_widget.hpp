// The timeline bar: play/pause, speed (x1 .. x1000), a scrub slider over the mission span, the
// time, and a list of routes to jump to (their start). Drives the shared TimeSource.
#pragma once

#include <QWidget>

#include "core/mission/mission.hpp"

class QComboBox;
class QLabel;
class QSlider;
class QToolButton;

namespace vizir::ui {

class TimeSource;

class TimelineWidget : public QWidget {
  Q_OBJECT

 public:
  /// Slider resolution.
  static constexpr double kSliderStep_s = 0.1;

  TimelineWidget(TimeSource* time, QWidget* parent = nullptr);

  QToolButton* playButton() const { return play_; }
  QComboBox* speedBox() const { return speed_; }
  QSlider* slider() const { return slider_; }
  QComboBox* routeBox() const { return routes_; }

 public slots:
  void setRoutes(const std::vector<vizir::RouteSpec>& routes);

 private:
  void syncSlider();

  TimeSource* time_;
  QToolButton* play_;
  QComboBox* speed_;
  QSlider* slider_;
  QLabel* label_;
  QComboBox* routes_;
  std::vector<double> routeStarts_;
  bool syncing_ = false;
};

}  // namespace vizir::ui
