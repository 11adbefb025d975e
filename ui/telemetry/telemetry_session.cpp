#include "ui/telemetry/telemetry_session.hpp"

#include <QFileInfo>
#include <algorithm>
#include <cmath>

#include "core/simulation/plan_reference.hpp"
#include "core/telemetry/attitude_frame.hpp"
#include "core/telemetry/telemetry_file.hpp"
#include "core/util/errors.hpp"

namespace vizir::ui {
namespace {

std::optional<JulianDate2> epochOf(const ComputeResultPtr& result) {
  if (!result) return std::nullopt;
  const auto cal = parseUtcIso8601(result->mission.epoch_utc);
  return cal ? utcToJulianDate(*cal) : std::nullopt;
}

std::optional<Eigen::Quaterniond> mountOf(const ComputeResultPtr& result) {
  if (!result) return std::nullopt;
  return cameraFromBody(result->mission.camera);
}

/// `progress` for the part [from, to] of the whole work.
Progress part(const Progress& progress, double from, double to) {
  Progress p;
  p.cancel = progress.cancel;
  p.report = [&progress, from, to](double f, const std::string& stage) { progress(from + (to - from) * f, stage); };
  return p;
}

/// The replay of `tm` with its attitude as the body's through `mount` (an AEM's
/// INSTRUMENT_1 is the camera: attitude_frame.hpp).
std::shared_ptr<const TelemetryReplay> replayOf(const Telemetry& tm, const std::optional<Eigen::Quaterniond>& mount,
                                                const Progress& progress) {
  ReplayOptions o;
  o.progress = progress;
  return std::make_shared<const TelemetryReplay>(
      TelemetryReplay::build(attitudeToBody(tm, mount, "open its mission first"), o));
}

bool hasCameraAttitude(const Telemetry& tm) {
  for (const TelemetryAttitudeFrame& f : tm.attitude_frames)
    if (attitudeFrameKind(f.name) == AttitudeFrameKind::Camera) return true;
  return false;
}

Discrepancy discrepancyIn(const ReplaySample& s, const ComputeResult& result, const Eigen::Quaterniond& mount) {
  const int k = result.routeAt(s.t_s);
  if (k >= 0 && result.routes[k].plan && result.routes[k].guidance)
    return discrepancyAgainst(s, result.routes[k].sampleAt(s.t_s), mount);
  Discrepancy d;
  d.t_s = s.t_s;
  return d;
}

}  // namespace

std::vector<Discrepancy> discrepanciesAgainst(const TelemetryReplay& replay, const ComputeResult& result,
                                              size_t max_samples, const Progress& progress) {
  const Eigen::Quaterniond mount = cameraFromBody(result.mission.camera);
  const double span = replay.t1_s() - replay.t0_s();
  const size_t n = std::max<size_t>(2, max_samples);
  std::vector<Discrepancy> out;
  out.reserve(n);
  for (size_t i = 0; i < n; ++i) {
    if (i % 256 == 0) progress(static_cast<double>(i) / static_cast<double>(n), "against the plan");
    const double t = replay.t0_s() + span * static_cast<double>(i) / static_cast<double>(n - 1);
    out.push_back(discrepancyIn(replay.at(t), result, mount));
  }
  return out;
}

TelemetrySession::TelemetrySession(QObject* parent)
    : QObject(parent),
      discrepancies_(std::make_shared<std::vector<Discrepancy>>()),
      job_(new BackgroundJob(this)) {
  connect(job_, &BackgroundJob::busyChanged, this, &TelemetrySession::busyChanged);
  connect(job_, &BackgroundJob::progressed, this, &TelemetrySession::progressed);
  connect(job_, &BackgroundJob::cancelled, this, &TelemetrySession::cancelled);
}

TelemetrySession::~TelemetrySession() {
  job_->cancel();
  job_->wait();
}

void TelemetrySession::cancel() { job_->cancel(); }

namespace {

/// What a worker hands to the GUI thread.
struct Outcome {
  std::shared_ptr<const TelemetryReplay> replay;
  std::shared_ptr<const Telemetry> raw;  ///< the file as read, when its attitude is the camera's
  std::shared_ptr<const std::vector<Discrepancy>> discrepancies;
  QString error;
};

}  // namespace

void TelemetrySession::load(const QString& path, ComputeResultPtr result,
                            std::optional<Eigen::Quaterniond> mount_without_result) {
  result_ = result;
  const std::optional<Eigen::Quaterniond> mount = result ? mountOf(result) : mount_without_result;
  auto out = std::make_shared<Outcome>();
  job_->run(
      [path, result, mount, out](const Progress& progress) {
        try {
          progress(0.0, "reading");
          auto tm = std::make_shared<const Telemetry>(readTelemetryFile(path.toStdString(), epochOf(result)));
          auto replay = replayOf(*tm, mount, part(progress, 0.2, result ? 0.9 : 1.0));
          if (hasCameraAttitude(*tm)) out->raw = tm;  // to convert again with a new mount
          out->discrepancies = std::make_shared<const std::vector<Discrepancy>>(
              result ? discrepanciesAgainst(*replay, *result, 4000, part(progress, 0.9, 1.0))
                     : std::vector<Discrepancy>());
          progress(1.0, "done");
          out->replay = replay;
        } catch (const Cancelled&) {
          throw;
        } catch (const std::exception& e) {  // InputError, NoSolutionError, bad_alloc
          out->error = QString::fromStdString(e.what());
        }
      },
      [this, path, mount, out] {
        if (!out->replay) {
          emit failed(tr("Cannot open the telemetry “%1”.").arg(QFileInfo(path).fileName()), {out->error});
          return;
        }
        path_ = path;
        camera_telemetry_ = out->raw;
        replay_mount_ = mount;
        replay_ = out->replay;
        discrepancies_ = out->discrepancies;
        emit loaded();
      });
}

void TelemetrySession::setResult(ComputeResultPtr result) {
  result_ = result;
  if (!replay_ || !result) return;
  const std::shared_ptr<const TelemetryReplay> replay = replay_;
  const std::shared_ptr<const Telemetry> raw = camera_telemetry_;
  const std::optional<Eigen::Quaterniond> mount = mountOf(result);
  // A camera attitude (AEM INSTRUMENT_1) was turned into the body through the old mission's
  // mount: with another mount the body attitude is another one, so the replay is rebuilt.
  const bool rebuild = raw && !(replay_mount_ && mount && replay_mount_->coeffs() == mount->coeffs());
  auto out = std::make_shared<Outcome>();
  job_->run(
      [replay, raw, rebuild, result, mount, out](const Progress& progress) {
        try {
          out->replay = rebuild ? replayOf(*raw, mount, part(progress, 0.0, 0.8)) : replay;
          out->discrepancies = std::make_shared<const std::vector<Discrepancy>>(
              discrepanciesAgainst(*out->replay, *result, 4000, part(progress, rebuild ? 0.8 : 0.0, 1.0)));
        } catch (const Cancelled&) {
          throw;
        } catch (const std::exception& e) {
          out->error = QString::fromStdString(e.what());
        }
      },
      [this, replay, mount, out] {
        if (replay != replay_) return;  // another file came meanwhile
        if (!out->discrepancies) {
          emit failed(tr("Cannot replay the telemetry “%1” against this mission.").arg(QFileInfo(path_).fileName()),
                      {out->error});
          return;
        }
        replay_ = out->replay;
        replay_mount_ = mount;
        discrepancies_ = out->discrepancies;
        emit loaded();
      });
}

TelemetryViewState TelemetrySession::stateAt(double t_s) const {
  TelemetryViewState s;
  if (!replay_) return s;
  s.loaded = true;
  s.sample = replay_->at(t_s);
  if (result_) s.vs_plan = discrepancyIn(s.sample, *result_, cameraFromBody(result_->mission.camera));
  return s;
}

}  // namespace vizir::ui
