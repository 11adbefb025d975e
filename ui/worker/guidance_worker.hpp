// The computation thread (the lifecycle of Qt's Mandelbrot example): request() hands over a
// snapshot of the mission and restarts a running computation (its cancel flag is raised, core
// throws Cancelled at its next progress call); cancel() drops the work in hand; the destructor
// aborts and waits. Results travel by queued signal as immutable shared pointers.
#pragma once

#include <QMutex>
#include <QThread>
#include <QWaitCondition>
#include <atomic>
#include <memory>
#include <optional>

#include "core/mission/mission.hpp"
#include "ui/worker/mission_computation.hpp"

namespace vizir::ui {

using ComputeResultPtr = std::shared_ptr<const ComputeResult>;

class GuidanceWorker : public QThread {
  Q_OBJECT

 public:
  explicit GuidanceWorker(QObject* parent = nullptr);
  ~GuidanceWorker() override;

  /// Computes `mission` (copied); returns the request's generation number (1, 2, ...).
  quint64 request(const Mission& mission);
  /// Stops the computation in progress and forgets a pending one.
  void cancel();

 signals:
  void computationStarted(quint64 generation);
  void progressed(quint64 generation, double fraction, const QString& stage);
  void computed(quint64 generation, vizir::ui::ComputeResultPtr result);
  void computationCancelled(quint64 generation);
  void computationFailed(quint64 generation, const QString& message);

 protected:
  void run() override;

 private:
  QMutex mutex_;
  QWaitCondition condition_;
  std::optional<Mission> pending_;
  quint64 generation_ = 0;
  bool abort_ = false;
  std::atomic<bool> cancel_{false};
};

}  // namespace vizir::ui

Q_DECLARE_METATYPE(vizir::ui::ComputeResultPtr)
