#include "ui/imv/imv_map_computer.hpp"

#include <QThread>
#include <exception>

#include "core/util/progress.hpp"

namespace vizir::ui {

ImvMapComputer::ImvMapComputer(QObject* parent) : QObject(parent) {}

ImvMapComputer::~ImvMapComputer() {
  if (cancel_) *cancel_ = true;
  // Every job's thread is a child: raise no more flags (only the latest can still run
  // uncancelled), wait for them before QObject deletes the children.
  for (QThread* t : findChildren<QThread*>()) t->wait();
}

int ImvMapComputer::runningJobs() const {
  int n = 0;
  for (const QThread* t : findChildren<QThread*>()) n += t->isFinished() ? 0 : 1;
  return n;
}

quint64 ImvMapComputer::request(ComputeResultPtr result, const ImvMapOptions& options) {
  if (cancel_) *cancel_ = true;
  const quint64 gen = ++latest_;
  auto flag = std::make_shared<std::atomic<bool>>(false);
  cancel_ = flag;
  setBusy(true);
  QThread* thread = QThread::create([this, gen, flag, result, options] {
    Progress progress;
    progress.cancel = flag.get();
    progress.report = [this, gen](double f, const std::string&) {
      QMetaObject::invokeMethod(this, [this, gen, f] {
        if (gen == latest_) emit progressed(gen, f);
      }, Qt::QueuedConnection);
    };
    std::shared_ptr<const ImvMapGrid> grid;
    QString error;
    bool wasCancelled = false;
    try {
      if (!result || !result->environment) throw std::runtime_error("no computed orbit");
      grid = std::make_shared<const ImvMapGrid>(
          makeImvMapGrid(computeImvMap(*result->environment, options, progress), options));
    } catch (const Cancelled&) {
      wasCancelled = true;
    } catch (const std::exception& e) {
      error = QString::fromStdString(e.what());
    }
    // `this` outlives the thread (the destructor waits), so the queued call is safe to post.
    QMetaObject::invokeMethod(this, [this, gen, grid, error, wasCancelled] {
      finish(gen, grid, error, wasCancelled);
    }, Qt::QueuedConnection);
  });
  thread->setParent(this);
  connect(thread, &QThread::finished, thread, &QObject::deleteLater);
  thread->start();
  return gen;
}

void ImvMapComputer::cancel() {
  if (cancel_) *cancel_ = true;
  if (busy_) {
    emit cancelled(latest_);
    ++latest_;  // whatever the job still delivers is stale
    setBusy(false);
  }
}

void ImvMapComputer::finish(quint64 gen, std::shared_ptr<const ImvMapGrid> grid, const QString& error,
                            bool wasCancelled) {
  if (gen != latest_) return;  // replaced: its successor reports
  setBusy(false);
  if (wasCancelled)
    emit cancelled(gen);
  else if (grid)
    emit computed(gen, std::move(grid));
  else
    emit failed(gen, error);
}

void ImvMapComputer::setBusy(bool b) {
  if (b == busy_) return;
  busy_ = b;
  emit busyChanged(b);
}

}  // namespace vizir::ui
