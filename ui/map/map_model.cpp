#include "ui/map/map_model.hpp"

#include <QFileInfo>
#include <cmath>

#include "core/earth/sun.hpp"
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
  emit changed();
}

void MapModel::clearPreview() {
  previewRoute_ = -1;
  preview_.clear();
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
  emit changed();
}

void MapModel::setResult(const ComputeResultPtr& r) {
  result_ = r;
  updateInstant();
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
  emit selectionChanged(selRoute_, selPoint_);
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
    footprint_ = footprintAt(*o.plan, o.plan->sample(*o.guidance, t_s_), o.guidance->height_m);
  }
}

}  // namespace vizir::ui
