#include "ui/targets/targets_session.hpp"

#include <QCoreApplication>
#include <exception>

#include "ui/worker/background_job.hpp"

namespace vizir::ui {

TargetsSession::TargetsSession(QObject* parent) : QObject(parent), job_(new BackgroundJob(this)) {
  qRegisterMetaType<vizir::ui::TargetsRunPtr>();
  connect(job_, &BackgroundJob::busyChanged, this, &TargetsSession::busyChanged);
  connect(job_, &BackgroundJob::progressed, this, &TargetsSession::progressed);
  connect(job_, &BackgroundJob::cancelled, this, &TargetsSession::cancelled);
}

TargetsSession::~TargetsSession() {
  job_->cancel();
  job_->wait();
}

bool TargetsSession::isBusy() const { return job_->isBusy(); }

void TargetsSession::cancel() { job_->cancel(); }

void TargetsSession::clear() { result_.reset(); }

void TargetsSession::waitForIdle() {
  while (job_->isBusy()) {
    job_->wait();
    QCoreApplication::processEvents();  // the queued outcome
  }
}

void TargetsSession::computeOpportunities(const Mission& mission, double t0_s, double t1_s) {
  start(mission, t0_s, t1_s, false);
}

void TargetsSession::plan(const Mission& mission, double t0_s, double t1_s) {
  start(mission, t0_s, t1_s, true);
}

void TargetsSession::start(const Mission& mission, double t0_s, double t1_s, bool plan) {
  auto run = std::make_shared<TargetsRun>();
  run->mission = mission;
  run->t0_s = t0_s;
  run->t1_s = t1_s;
  auto error = std::make_shared<QString>();
  job_->run(
      [run, plan, error](const Progress& progress) {
        try {
          if (plan) {
            run->plan = planTargets(run->mission, run->mission.targets, run->t0_s, run->t1_s, progress);
            run->opportunities = run->plan->opportunities;
          } else {
            run->opportunities =
                vizir::computeOpportunities(run->mission, run->mission.targets, run->t0_s, run->t1_s, {}, progress);
          }
        } catch (const Cancelled&) {
          throw;
        } catch (const std::exception& e) {  // InputError (the span, the orbit), NoSolutionError
          *error = QString::fromStdString(e.what());
        }
      },
      [this, run, error] {
        if (!error->isEmpty()) {
          emit failed(*error);
          return;
        }
        result_ = run;
        emit computed(result_);
      });
}

}  // namespace vizir::ui
