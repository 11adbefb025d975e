// One piece of work at a time on a worker thread, for the features whose computation is asked
// for by a button rather than by every edit (telemetry replay, targets' opportunities and plan):
// run() waits for the previous work, starts `work` on a new thread with a fresh cancel flag
// (core's Progress: the work's progress calls throw Cancelled once cancel() is called) and
// then, back on the GUI thread, calls `done` unless it was cancelled (cancelled() then).
// Progress reaches the GUI thread as progressed(), at most once per 1/1000 and stage.
#pragma once

#include <QObject>
#include <QPointer>
#include <QThread>
#include <atomic>
#include <functional>
#include <memory>

#include "core/util/progress.hpp"

namespace vizir::ui {

class BackgroundJob : public QObject {
  Q_OBJECT

 public:
  explicit BackgroundJob(QObject* parent = nullptr);
  ~BackgroundJob() override;  ///< cancels and waits

  void run(std::function<void(const Progress& progress)> work, std::function<void()> done);
  /// Stops the work in progress: cancelled() follows, `done` is not called.
  void cancel();
  /// Blocks until the work in progress (if any) has returned.
  void wait();
  bool isBusy() const { return busy_; }

 signals:
  void busyChanged(bool busy);
  /// The work's progress, fraction in [0, 1], and what it is doing.
  void progressed(double fraction, const QString& stage);
  void cancelled();

 private:
  void setBusy(bool busy);

  QPointer<QThread> worker_;
  std::shared_ptr<std::atomic<bool>> cancel_;  ///< the running work's flag
  int job_ = 0;                                ///< the latest work's number
  bool busy_ = false;
};

}  // namespace vizir::ui
