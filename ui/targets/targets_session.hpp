// The Targets dock's computations on a worker thread (ui/worker/background_job.hpp: progress,
// cancel): computeOpportunities() and plan() call exactly what `vizir-cli opportunities` and
// `vizir-cli plan` call (core/opportunity: computeOpportunities, planTargets) with the mission's
// own "targets" section, so what the dock shows is what the batch writes. A result replaces the
// previous one at once (an immutable TargetsRun); a failed or cancelled run leaves it.
#pragma once

#include <QObject>

#include "ui/targets/targets_run.hpp"

namespace vizir::ui {

class BackgroundJob;

class TargetsSession : public QObject {
  Q_OBJECT

 public:
  explicit TargetsSession(QObject* parent = nullptr);
  ~TargetsSession() override;

  /// Every window of the mission's targets in [t0, t1] with its route's verdict.
  void computeOpportunities(const Mission& mission, double t0_s, double t1_s);
  /// A day's plan of the mission's targets in [t0, t1] (its opportunities included).
  void plan(const Mission& mission, double t0_s, double t1_s);
  void cancel();
  /// Forgets the result (targets replaced: its indices no longer mean anything).
  void clear();

  const TargetsRunPtr& result() const { return result_; }
  bool isBusy() const;
  /// Blocks until the work in progress has finished and its outcome is published (tests).
  void waitForIdle();

 signals:
  void computed(const vizir::ui::TargetsRunPtr& run);
  void failed(const QString& message);
  void cancelled();
  void busyChanged(bool busy);
  void progressed(double fraction, const QString& stage);

 private:
  void start(const Mission& mission, double t0_s, double t1_s, bool plan);

  BackgroundJob* job_;
  TargetsRunPtr result_;
};

}  // namespace vizir::ui

Q_DECLARE_METATYPE(vizir::ui::TargetsRunPtr)
