// Keeps the views' results in step with the document: every mission change restarts a debounce
// timer; when it fires, the worker computes a snapshot. A result replaces the current one at
// once (one pointer swap) and only if it belongs to the latest request. computeNow() is the
// synchronous path of the --screenshot batch mode.
#pragma once

#include <QObject>
#include <QTimer>

#include "ui/worker/guidance_worker.hpp"

namespace vizir::ui {

class MissionDocument;

class ComputeController : public QObject {
  Q_OBJECT

 public:
  static constexpr int kDebounce_ms = 300;

  explicit ComputeController(MissionDocument* doc, QObject* parent = nullptr);

  const ComputeResultPtr& result() const { return result_; }
  bool isBusy() const { return busy_; }
  /// Recomputation after each edit (on by default).
  void setAutoCompute(bool on) { auto_ = on; }

 public slots:
  /// Computes now in the worker (no debounce).
  void compute();
  /// Cancels the computation in progress.
  void cancel();
  /// Computes on the calling thread and publishes the result before returning.
  void computeNow();

 signals:
  void resultChanged(const vizir::ui::ComputeResultPtr& result);
  void busyChanged(bool busy);
  void progressed(double fraction, const QString& stage);
  /// A line for the messages dock (errors of the result, cancellation).
  void message(const QString& line);

 private:
  void publish(ComputeResultPtr r);
  void setBusy(bool b);

  MissionDocument* doc_;
  GuidanceWorker worker_;
  QTimer debounce_;
  ComputeResultPtr result_;
  quint64 latest_ = 0;
  bool busy_ = false;
  bool auto_ = true;
};

}  // namespace vizir::ui
