// Computes IMV maps (computeImvMap) off the GUI thread, one QThread a request: request() raises
// the cancel flag of the job in progress (core throws Cancelled after its current grid row) and
// starts the new one at once, so a long map is replaced without waiting for it; only the latest
// request's progress and result are delivered, on the GUI thread. The destructor cancels and
// waits for every job.
#pragma once

#include <QObject>
#include <QString>
#include <atomic>
#include <memory>

#include "ui/imv/imv_map_grid.hpp"
#include "ui/worker/guidance_worker.hpp"

namespace vizir::ui {

class ImvMapComputer : public QObject {
  Q_OBJECT

 public:
  explicit ImvMapComputer(QObject* parent = nullptr);
  ~ImvMapComputer() override;

  /// Maps `options` over the result's environment (kept alive by the job); returns the request's
  /// generation (1, 2, ...). The result must have an environment covering options.t_s.
  quint64 request(ComputeResultPtr result, const ImvMapOptions& options);
  /// Cancels the job in progress (its `cancelled` follows when it stops).
  void cancel();
  bool isBusy() const { return busy_; }
  quint64 latest() const { return latest_; }
  /// Jobs whose thread has not finished yet (cancelled ones included).
  int runningJobs() const;

 signals:
  void progressed(quint64 generation, double fraction);
  void computed(quint64 generation, std::shared_ptr<const vizir::ui::ImvMapGrid> grid);
  void failed(quint64 generation, const QString& message);
  void cancelled(quint64 generation);
  void busyChanged(bool busy);

 private:
  void finish(quint64 generation, std::shared_ptr<const ImvMapGrid> grid, const QString& error,
              bool wasCancelled);
  void setBusy(bool b);

  quint64 latest_ = 0;
  std::shared_ptr<std::atomic<bool>> cancel_;  ///< the latest job's flag
  bool busy_ = false;
};

}  // namespace vizir::ui

Q_DECLARE_METATYPE(std::shared_ptr<const vizir::ui::ImvMapGrid>)
