// A loaded telemetry file in the GUI: load() reads it (any format of core/telemetry/
// telemetry_file.hpp, as the CLI; the mission's epoch for relative times, its camera mount for
// an AEM's INSTRUMENT_1 = camera attitude) and builds the TelemetryReplay on a worker thread,
// then computes the discrepancies against the current computation's guidance (every route with
// a plan) there too, and publishes everything at once on the GUI thread (loaded() or failed()).
// The work reports progressed() (reading, then the replay's stages, then the discrepancies) and
// stops at cancel() (cancelled(): the previous telemetry stays). setResult() recomputes the
// discrepancies for a new computation (and the replay, when a camera attitude meets another
// mount). Immutable results behind shared pointers.
#pragma once

#include <QObject>
#include <QStringList>
#include <memory>
#include <optional>
#include <vector>

#include "ui/telemetry/telemetry_view_state.hpp"
#include "ui/worker/background_job.hpp"
#include "ui/worker/guidance_worker.hpp"

namespace vizir::ui {

class TelemetrySession : public QObject {
  Q_OBJECT

 public:
  explicit TelemetrySession(QObject* parent = nullptr);
  ~TelemetrySession() override;

  /// Starts reading `path` against `result` (may be null: no discrepancies, relative times only).
  /// An AEM's camera attitude (INSTRUMENT_1) becomes the body's through the mount of `result`'s
  /// mission, or without a result `mount_without_result` (the open mission's); neither: refused.
  void load(const QString& path, ComputeResultPtr result,
            std::optional<Eigen::Quaterniond> mount_without_result = std::nullopt);
  /// A new computation: the discrepancies are recomputed (off the GUI thread).
  void setResult(ComputeResultPtr result);

  /// Stops the work in progress (load or setResult): cancelled() follows, nothing changes.
  void cancel();

  bool isLoaded() const { return replay_ != nullptr; }
  bool isBusy() const { return job_->isBusy(); }
  QString path() const { return path_; }
  const std::shared_ptr<const TelemetryReplay>& replay() const { return replay_; }
  const std::vector<Discrepancy>& discrepancies() const { return *discrepancies_; }
  TelemetryViewState stateAt(double t_s) const;

 signals:
  void loaded();  ///< a replay (or new discrepancies) is in place
  void failed(const QString& summary, const QStringList& lines);
  void cancelled();
  void busyChanged(bool busy);
  /// The work's progress, fraction in [0, 1] rising, and what it is doing.
  void progressed(double fraction, const QString& stage);

 private:
  QString path_;
  ComputeResultPtr result_;
  std::shared_ptr<const TelemetryReplay> replay_;
  /// The file as read when its attitude is the camera's (AEM INSTRUMENT_1), and the mount the
  /// replay turned it into the body with: a mission with another mount rebuilds the replay.
  std::shared_ptr<const Telemetry> camera_telemetry_;
  std::optional<Eigen::Quaterniond> replay_mount_;
  std::shared_ptr<const std::vector<Discrepancy>> discrepancies_;
  BackgroundJob* job_;  ///< the worker thread: one work at a time, cancel, progress
};

/// The discrepancies of `replay` against every route of `result` with guidance (at most
/// max_samples over the replay's span).
std::vector<Discrepancy> discrepanciesAgainst(const TelemetryReplay& replay, const ComputeResult& result,
                                              size_t max_samples = 4000, const Progress& progress = {});

}  // namespace vizir::ui
