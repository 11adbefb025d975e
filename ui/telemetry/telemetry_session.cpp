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

/// The replay of `tm` with its attitude as the body's through `mount` (an AEM's
/// INSTRUMENT_1 is the camera: attitude_frame.hpp).
std::shared_ptr<const TelemetryReplay> replayOf(const Telemetry& tm, const std::optional<Eigen::Quaterniond>& mount) {
  const Telemetry body = attitudeToBody(tm, mount, "open its mission first");
  return std::make_shared<const TelemetryReplay>(TelemetryReplay::build(body));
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
                                              size_t max_samples) {
  const Eigen::Quaterniond mount = cameraFromBody(result.mission.camera);
  const double span = replay.t1_s() - replay.t0_s();
  const size_t n = std::max<size_t>(2, max_samples);
  std::vector<Discrepancy> out;
  out.reserve(n);
  for (size_t i = 0; i < n; ++i) {
    const double t = replay.t0_s() + span * static_cast<double>(i) / static_cast<double>(n - 1);
    out.push_back(discrepancyIn(replay.at(t), result, mount));
  }
  return out;
}

TelemetrySession::TelemetrySession(QObject* parent)
    : QObject(parent), discrepancies_(std::make_shared<std::vector<Discrepancy>>()) {}

TelemetrySession::~TelemetrySession() { waitForWorker(); }

void TelemetrySession::waitForWorker() {
  if (worker_) worker_->wait();
}

void TelemetrySession::run(std::function<void()> work) {
  waitForWorker();  // one at a time; a load is seconds at most
  busy_ = true;
  worker_ = QThread::create(std::move(work));
  connect(worker_, &QThread::finished, worker_, &QObject::deleteLater);
  worker_->start();
}

void TelemetrySession::load(const QString& path, ComputeResultPtr result,
                            std::optional<Eigen::Quaterniond> mount_without_result) {
  result_ = result;
  const std::optional<Eigen::Quaterniond> mount = result ? mountOf(result) : mount_without_result;
  run([this, path, result, mount] {
    std::shared_ptr<const TelemetryReplay> replay;
    std::shared_ptr<const Telemetry> raw;
    auto disc = std::make_shared<std::vector<Discrepancy>>();
    QString error;
    try {
      auto tm = std::make_shared<const Telemetry>(readTelemetryFile(path.toStdString(), epochOf(result)));
      replay = replayOf(*tm, mount);
      if (hasCameraAttitude(*tm)) raw = tm;  // to convert again with a new mount
      if (result) *disc = discrepanciesAgainst(*replay, *result);
    } catch (const std::exception& e) {  // InputError, NoSolutionError, bad_alloc
      error = QString::fromStdString(e.what());
    }
    QMetaObject::invokeMethod(this, [this, path, replay, raw, mount, disc, error] {
      busy_ = false;
      if (!replay) {
        emit failed(tr("Cannot open the telemetry “%1”.").arg(QFileInfo(path).fileName()), {error});
        return;
      }
      path_ = path;
      camera_telemetry_ = raw;
      replay_mount_ = mount;
      replay_ = replay;
      discrepancies_ = disc;
      emit loaded();
    }, Qt::QueuedConnection);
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
  run([this, replay, raw, rebuild, result, mount] {
    std::shared_ptr<const TelemetryReplay> now = replay;
    std::shared_ptr<const std::vector<Discrepancy>> disc;
    QString error;
    try {
      if (rebuild) now = replayOf(*raw, mount);
      disc = std::make_shared<const std::vector<Discrepancy>>(discrepanciesAgainst(*now, *result));
    } catch (const std::exception& e) {
      error = QString::fromStdString(e.what());
    }
    QMetaObject::invokeMethod(this, [this, replay, now, mount, disc, error] {
      busy_ = false;
      if (replay != replay_) return;  // another file came meanwhile
      if (!disc) {
        emit failed(tr("Cannot replay the telemetry “%1” against this mission.").arg(QFileInfo(path_).fileName()),
                    {error});
        return;
      }
      replay_ = now;
      replay_mount_ = mount;
      discrepancies_ = disc;
      emit loaded();
    }, Qt::QueuedConnection);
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
