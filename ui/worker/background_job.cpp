#include "ui/worker/background_job.hpp"

#include <algorithm>

namespace vizir::ui {

BackgroundJob::BackgroundJob(QObject* parent) : QObject(parent) {}

BackgroundJob::~BackgroundJob() {
  cancel();
  wait();
}

void BackgroundJob::wait() {
  if (worker_) worker_->wait();
}

void BackgroundJob::cancel() {
  if (cancel_) cancel_->store(true);
}

void BackgroundJob::setBusy(bool busy) {
  if (busy == busy_) return;
  busy_ = busy;
  emit busyChanged(busy);
}

void BackgroundJob::run(std::function<void(const Progress& progress)> work, std::function<void()> done) {
  wait();  // one at a time
  setBusy(true);
  auto flag = std::make_shared<std::atomic<bool>>(false);
  cancel_ = flag;
  const int job = ++job_;
  worker_ = QThread::create([this, flag, job, work = std::move(work), done = std::move(done)] {
    Progress progress;
    progress.cancel = flag.get();
    int shown = -1;  // in 1/1000: the GUI thread gets an event per step and stage, not per call
    std::string shown_stage;
    progress.report = [this, &shown, &shown_stage](double f, const std::string& stage) {
      const double clamped = std::clamp(f, 0.0, 1.0);
      const int now = static_cast<int>(clamped * 1000.0);
      if (now == shown && stage == shown_stage) return;
      shown = now;
      shown_stage = stage;
      const QString text = QString::fromStdString(stage);
      QMetaObject::invokeMethod(this, [this, clamped, text] { emit progressed(clamped, text); },
                                Qt::QueuedConnection);
    };
    bool cancelled = false;
    try {
      work(progress);
    } catch (const Cancelled&) {
      cancelled = true;
    }
    // On the GUI thread; a cancel() that came after the work's last check still cancels.
    QMetaObject::invokeMethod(this, [this, flag, job, cancelled, done] {
      if (job == job_) setBusy(false);  // not when a newer work has started meanwhile
      if (cancelled || flag->load()) {
        emit this->cancelled();
        return;
      }
      done();
    }, Qt::QueuedConnection);
  });
  connect(worker_, &QThread::finished, worker_, &QObject::deleteLater);
  worker_->start();
}

}  // namespace vizir::ui
