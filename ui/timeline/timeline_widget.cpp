#include "ui/timeline/timeline_widget.hpp"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSlider>
#include <QStyle>
#include <QToolButton>
#include <cmath>

#include "core/mission/mission_names.hpp"
#include "ui/timeline/time_source.hpp"

namespace vizir::ui {

TimelineWidget::TimelineWidget(TimeSource* time, QWidget* parent)
    : QWidget(parent),
      time_(time),
      play_(new QToolButton(this)),
      speed_(new QComboBox(this)),
      slider_(new QSlider(Qt::Horizontal, this)),
      label_(new QLabel(this)),
      routes_(new QComboBox(this)) {
  setObjectName(QStringLiteral("timeline"));
  play_->setObjectName(QStringLiteral("playButton"));
  play_->setIcon(style()->standardIcon(QStyle::SP_MediaPlay));
  play_->setToolTip(tr("Play / pause (Space)"));
  play_->setShortcut(QKeySequence(Qt::Key_Space));
  connect(play_, &QToolButton::clicked, this, [this] {
    if (time_->isPlaying()) time_->pause(); else time_->play();
  });
  connect(time_, &TimeSource::playingChanged, this, [this](bool on) {
    play_->setIcon(style()->standardIcon(on ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
  });
  speed_->setObjectName(QStringLiteral("speedBox"));
  for (int f : {1, 10, 100, 1000}) speed_->addItem(QStringLiteral("×%1").arg(f), f);
  speed_->setCurrentIndex(1);
  time_->setSpeed(10);
  connect(speed_, &QComboBox::currentIndexChanged, this,
          [this](int i) { time_->setSpeed(speed_->itemData(i).toDouble()); });
  slider_->setObjectName(QStringLiteral("timeSlider"));
  connect(slider_, &QSlider::valueChanged, this, [this](int v) {
    if (!syncing_) time_->setTime(time_->start_s() + v * kSliderStep_s);
  });
  label_->setMinimumWidth(90);
  routes_->setObjectName(QStringLiteral("routeJumpBox"));
  routes_->setToolTip(tr("Jump to the start of a route"));
  connect(routes_, &QComboBox::activated, this, [this](int i) {
    if (i > 0 && i - 1 < static_cast<int>(routeStarts_.size())) time_->setTime(routeStarts_[i - 1]);
  });
  auto* row = new QHBoxLayout(this);
  row->setContentsMargins(4, 2, 4, 2);
  row->addWidget(play_);
  row->addWidget(speed_);
  row->addWidget(slider_, 1);
  row->addWidget(label_);
  row->addWidget(routes_);
  connect(time_, &TimeSource::timeChanged, this, &TimelineWidget::syncSlider);
  connect(time_, &TimeSource::spanChanged, this, &TimelineWidget::syncSlider);
  setRoutes({});
  syncSlider();
}

void TimelineWidget::setRoutes(const std::vector<RouteSpec>& routes) {
  routes_->clear();
  routeStarts_.clear();
  routes_->addItem(tr("Jump to route…"));
  for (size_t k = 0; k < routes.size(); ++k) {
    const RouteSpec& r = routes[k];
    routes_->addItem(QStringLiteral("%1 %2 (%3 s)")
                         .arg(k)
                         .arg(r.name.empty() ? QString::fromLatin1(toString(r.kind))
                                             : QString::fromStdString(r.name))
                         .arg(r.start_s));
    routeStarts_.push_back(r.start_s);
  }
}

void TimelineWidget::syncSlider() {
  syncing_ = true;
  slider_->setRange(0, static_cast<int>(std::ceil((time_->end_s() - time_->start_s()) / kSliderStep_s)));
  slider_->setValue(static_cast<int>(std::lround((time_->time_s() - time_->start_s()) / kSliderStep_s)));
  syncing_ = false;
  label_->setText(tr("t = %1 s").arg(time_->time_s(), 0, 'f', 1));
}

}  // namespace vizir::ui
