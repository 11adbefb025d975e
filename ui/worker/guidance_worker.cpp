#include "ui/worker/guidance_worker.hpp"

#include <QMutexLocker>
#include <exception>

namespace vizir::ui {

GuidanceWorker::GuidanceWorker(QObject* parent) : QThread(parent) {
  qRegisterMetaType<vizir::ui::ComputeResultPtr>();
}

GuidanceWorker::~GuidanceWorker() {
  {
    QMutexLocker lock(&mutex_);
    abort_ = true;
    cancel_ = true;
    condition_.wakeOne();
  }
  wait();
}

quint64 GuidanceWorker::request(const Mission& mission) {
  QMutexLocker lock(&mutex_);
  pending_ = mission;
  cancel_ = true;  // restart: the running computation gives up at its next progress call
  const quint64 gen = ++generation_;
  if (!isRunning())
    start(QThread::LowPriority);
  else
    condition_.wakeOne();
  return gen;
}

void GuidanceWorker::cancel() {
  quint64 dropped = 0;
  {
    QMutexLocker lock(&mutex_);
    if (pending_) dropped = generation_;
    pending_.reset();
    cancel_ = true;
  }
  // A request the thread had not taken yet ends here, with the same signal.
  if (dropped) emit computationCancelled(dropped);
}

void GuidanceWorker::run() {
  for (;;) {
    Mission mission;
    quint64 gen = 0;
    {
      QMutexLocker lock(&mutex_);
      while (!pending_ && !abort_) condition_.wait(&mutex_);
      if (abort_) return;
      mission = std::move(*pending_);
      pending_.reset();
      gen = generation_;
      cancel_ = false;
    }
    emit computationStarted(gen);
    Progress progress;
    progress.cancel = &cancel_;
    progress.report = [this, gen](double f, const std::string& stage) {
      emit progressed(gen, f, QString::fromStdString(stage));
    };
    try {
      ComputeResultPtr result = computeMission(mission, progress);
      emit computed(gen, std::move(result));
    } catch (const Cancelled&) {
      emit computationCancelled(gen);
    } catch (const std::exception& e) {
      emit computationFailed(gen, QString::fromStdString(e.what()));
    }
  }
}

}  // namespace vizir::ui
