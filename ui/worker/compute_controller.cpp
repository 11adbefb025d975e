#include "ui/worker/compute_controller.hpp"

#include "ui/document/mission_document.hpp"

namespace vizir::ui {

ComputeController::ComputeController(MissionDocument* doc, QObject* parent)
    : QObject(parent), doc_(doc) {
  debounce_.setSingleShot(true);
  debounce_.setInterval(kDebounce_ms);
  connect(&debounce_, &QTimer::timeout, this, &ComputeController::compute);
  connect(doc_, &MissionDocument::missionChanged, this, [this] {
    if (auto_) debounce_.start();
  });
  connect(&worker_, &GuidanceWorker::progressed, this,
          [this](quint64 gen, double f, const QString& stage) {
            if (gen == latest_) emit progressed(f, stage);
          });
  connect(&worker_, &GuidanceWorker::computed, this,
          [this](quint64 gen, const ComputeResultPtr& r) {
            if (gen != latest_) return;
            setBusy(false);
            publish(r);
          });
  connect(&worker_, &GuidanceWorker::computationCancelled, this, [this](quint64 gen) {
    if (gen != latest_) return;
    setBusy(false);
    emit message(tr("Computation cancelled"));
  });
  connect(&worker_, &GuidanceWorker::computationFailed, this,
          [this](quint64 gen, const QString& m) {
            if (gen != latest_) return;
            setBusy(false);
            emit message(tr("Computation failed: %1").arg(m));
          });
}

void ComputeController::compute() {
  debounce_.stop();
  latest_ = worker_.request(doc_->mission());
  setBusy(true);
}

void ComputeController::cancel() {
  debounce_.stop();
  worker_.cancel();
}

void ComputeController::computeNow() {
  debounce_.stop();
  worker_.cancel();
  latest_ = 0;  // no worker generation is 0: whatever is in flight is ignored
  setBusy(false);
  publish(computeMission(doc_->mission()));
}

void ComputeController::publish(ComputeResultPtr r) {
  result_ = std::move(r);
  for (const auto& e : result_->errors) emit message(QString::fromStdString(e));
  emit resultChanged(result_);
}

void ComputeController::setBusy(bool b) {
  if (b == busy_) return;
  busy_ = b;
  emit busyChanged(b);
}

}  // namespace vizir::ui
