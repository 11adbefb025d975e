#include "ui/map/map_model.hpp"

#include "core/planning/route_start.hpp"

#include <QFileInfo>
#include <algorithm>
#include <cmath>

#include "core/earth/sun.hpp"
#include "core/util/errors.hpp"
#include "ui/document/route_points.hpp"

namespace vizir::ui {

MapModel::MapModel(QObject* parent) : QObject(parent) {
  if (!QFileInfo::exists(QString::fromLatin1(kDayImagePath)))
    dayProblem_ = tr("No Earth image at %1 (Debian package xplanet-images): plain ocean shown")
                      .arg(QString::fromLatin1(kDayImagePath));
  else if (!day_.load(QString::fromLatin1(kDayImagePath)))
    dayProblem_ = tr("Cannot read the Earth image %1: plain ocean shown")
                      .arg(QString::fromLatin1(kDayImagePath));
  else
    day_ = day_.convertToFormat(QImage::Format_RGB32);
}

void MapModel::setPreview(int route, std::vector<LatLonDeg> points) {
  previewRoute_ = route;
  preview_ = std::move(points);
  updateVisibility();
  updateCurvature(route);
  emit changed();
}

void MapModel::clearPreview() {
  const int route = previewRoute_;
  previewRoute_ = -1;
  preview_.clear();
  updateVisibility();
  if (route >= 0) updateCurvature(route);
  emit changed();
}

std::vector<LatLonDeg> MapModel::pointsOf(int route) const {
  if (route == previewRoute_) return preview_;
  if (route < 0 || route >= static_cast<int>(mission_.routes.size())) return {};
  return routePoints(mission_.routes[route]);
}

void MapModel::setMission(const Mission& m) {
  mission_ = m;
  if (selRoute_ >= static_cast<int>(m.routes.size())) select(-1);
  if (selRoute_ >= 0 && selPoint_ >= static_cast<int>(routePoints(m.routes[selRoute_]).size()))
    select(selRoute_, -1);
  updateVisibility();
  updateCurvature(-1);
  emit changed();
}

void MapModel::setResult(const ComputeResultPtr& r) {
  result_ = r;
  updateInstant();
  updateVisibility();
  updateCurvature(-1);
  emit changed();
}

void MapModel::setTime(double t_s) {
  t_s_ = t_s;
  updateInstant();
  emit changed();
}

void MapModel::select(int route, int point) {
  if (route == selRoute_ && point == selPoint_) return;
  selRoute_ = route;
  selPoint_ = route < 0 ? -1 : point;
  updateVisibility();
  emit selectionChanged(selRoute_, selPoint_);
  emit changed();
}

void MapModel::setTargetStatuses(const std::vector<TargetStatus>& status) {
  targetStatuses_ = status;
  emit changed();
}

void MapModel::updateInstant() {
  subSolar_.reset();
  footprint_.clear();
  active_ = -1;
  if (!result_ || !result_->environment) return;
  const GuidanceEnvironment& env = *result_->environment;
  // Sub-solar point: the Sun's direction (core/earth/sun.hpp) in ECEF; its geocentric latitude
  // differs from the geodetic one by < 0.2 deg, invisible at map scale.
  const Eigen::Vector3d s =
      env.earthRotation().R_ecef_from_eci(t_s_) * sunDirectionEci(env.clock().tt(t_s_));
  subSolar_ = GeoDeg{std::asin(s.z()) * 180.0 / M_PI, std::atan2(s.y(), s.x()) * 180.0 / M_PI};
  active_ = result_->routeAt(t_s_);
  if (active_ >= 0) {
    const RouteOutcome& o = result_->routes[active_];
    footprint_ = footprintAt(*o.plan, o.sampleAt(t_s_), o.stretchAt(t_s_)->guidance->height_m);
  }
}

void MapModel::updateVisibility() {
  visibility_ = {};
  if (!result_ || !result_->environment || selRoute_ < 0 || selRoute_ >= static_cast<int>(mission_.routes.size()))
    return;
  const RouteSpec& spec = mission_.routes[selRoute_];
  const std::vector<LatLonDeg> pts = pointsOf(selRoute_);
  if (pts.empty() || spec.kind == RouteKind::Track) return;
  const GuidanceEnvironment& env = *result_->environment;
  const double limit = mission_.spacecraft.max_off_nadir_deg;
  visibility_.route = selRoute_;
  try {
    visibility_.windows =
        visibilityWindows(env, pts, spec.height_m, limit, result_->span_t0_s, result_->span_t1_s, kGroundTrackStep_s);
    // The route's span as requested, inside what the environment covers.
    const double t0 = std::clamp(spec.start_s, result_->span_t0_s, result_->span_t1_s);
    const double t1 = std::clamp(spec.start_s + spec.duration_s.value_or(60.0), t0, result_->span_t1_s);
    for (const LatLonDeg& p : pts) visibility_.point_off_nadir_deg.push_back(minOffNadirDeg(env, p, spec.height_m, t0, t1));
  } catch (const InputError&) {  // the orbit stops inside the span (a TLE's decay): nothing shown
    visibility_ = {};
  }
}

const std::optional<RouteCurvatureMarks>& MapModel::curvatureMarks(int route) const {
  static const std::optional<RouteCurvatureMarks> none;
  return route >= 0 && route < static_cast<int>(curvature_.size()) ? curvature_[route] : none;
}

void MapModel::updateCurvature(int route) {
  const int n = static_cast<int>(mission_.routes.size());
  curvature_.resize(static_cast<size_t>(n));
  const GuidanceEnvironment* env = result_ ? result_->environment.get() : nullptr;
  const double t0 = result_ ? result_->span_t0_s : 0.0, t1 = result_ ? result_->span_t1_s : 0.0;
  for (int k = route < 0 ? 0 : route; k < (route < 0 ? n : std::min(n, route + 1)); ++k)
    curvature_[k] = routeCurvatureMarks(mission_, mission_.routes[k], pointsOf(k), env, t0, t1);
}

std::optional<double> MapModel::drawnRouteStart(const RouteSpec& spec,
                                                const std::vector<LatLonDeg>& points) const {
  if (!result_ || !result_->environment) return std::nullopt;
  constexpr double kOrbit_s = 6000.0;
  if (startEnvOf_ != result_.get()) {
    startEnvOf_ = result_.get();
    startT0_s_ = std::max(0.0, result_->span_t0_s - kOrbit_s);
    startT1_s_ = result_->span_t1_s + kOrbit_s;
    try {
      startEnv_ = std::make_shared<const GuidanceEnvironment>(result_->mission, startT0_s_, startT1_s_);
    } catch (const std::exception&) {
      startEnv_ = result_->environment;  // the result's own span
      startT0_s_ = result_->span_t0_s;
      startT1_s_ = result_->span_t1_s;
    }
    // An ephemeris file's orbit exists over its span only.
    startT0_s_ = std::max(startT0_s_, std::min(result_->span_t0_s, startEnv_->ephemeris().validFrom_s()));
    startT1_s_ = std::min(startT1_s_, std::max(result_->span_t1_s, startEnv_->ephemeris().validTo_s()));
  }
  std::optional<RouteStart> s;
  try {
    s = bestRouteStart(mission_, spec, points, *startEnv_, startT0_s_, startT1_s_);
  } catch (const InputError&) {  // the orbit stops inside the span (a TLE's decay): no start
    return std::nullopt;
  }
  if (!s) return std::nullopt;
  const double lo = std::ceil(s->window.t0_s), hi = std::floor(s->window.t1_s - s->duration_s);
  return lo <= hi ? std::clamp(std::round(s->start_s), lo, hi) : std::round(s->start_s);
}

double MapModel::snapStart(const std::vector<LatLonDeg>& points, double height_m, double t_s) const {
  if (!result_ || !result_->environment || points.empty()) return t_s;
  try {
    const auto w = visibilityWindows(*result_->environment, points, height_m, mission_.spacecraft.max_off_nadir_deg,
                                     result_->span_t0_s, result_->span_t1_s, kGroundTrackStep_s);
    return snapIntoWindows(w, t_s).value_or(t_s);
  } catch (const InputError&) {  // the orbit stops inside the span (a TLE's decay)
    return t_s;
  }
}

}  // namespace vizir::ui
