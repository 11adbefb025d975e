#include "ui/telemetry/telemetry_session.hpp"

#include <QFileInfo>
#include <algorithm>
#include <cmath>

#include "core/simulation/plan_reference.hpp"
#include "core/telemetry/telemetry_file.hpp"
#include "core/util/errors.hpp"

namespace vizir::ui {
namespace {

std::optional<JulianDate2> epochOf(const ComputeResultPtr& result) {
  if (!result) return std::nullopt;
  const auto cal = parseUtcIso8601(result->mission.epoch_utc);
  return cal ? utcToJulianDate(*cal) : std::nullopt;
}

Discrepancy discrepancyIn(const ReplaySample& s, const ComputeResult& result, const Eigen::Quaterniond& mount) {
  const int k = result.routeAt(s.t_s);
  if (k >= 0 && result.routes[k].plan && result.routes[k].guidance)
    return discrepancyAgainst(s, result.routes[k].plan->sample(*result.routes[k].guidance, s.t_s), mount);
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

void TelemetrySession::load(const QString& path, ComputeResultPtr result) {
  result_ = result;
  run([this, path, result] {
    std::shared_ptr<const TelemetryReplay> replay;
    auto disc = std::make_shared<std::vector<Discrepancy>>();
    QString error;
    try {
      const Telemetry tm = readTelemetryFile(path.toStdString(), epochOf(result));
      replay = std::make_shared<const TelemetryReplay>(TelemetryReplay::build(tm));
      if (result) *disc = discrepanciesAgainst(*replay, *result);
    } catch (const std::exception& e) {  // InputError, NoSolutionError, bad_alloc
      error = QString::fromStdString(e.what());
    }
    QMetaObject::invokeMethod(this, [this, path, replay, disc, error] {
      busy_ = false;
      if (!replay) {
        emit failed(tr("Cannot open the telemetry “%1”.").arg(QFileInfo(path).fileName()), {error});
        return;
      }
      path_ = path;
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
  run([this, replay, result] {
    auto disc = std::make_shared<const std::vector<Discrepancy>>(discrepanciesAgainst(*replay, *result));
    QMetaObject::invokeMethod(this, [this, replay, disc] {
      busy_ = false;
      if (replay != replay_) return;  // another file came meanwhile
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
