#include "ui/map/map_view.hpp"

#include <algorithm>
#include <cmath>

namespace vizir::ui {

double wrapLon_deg(double lon) {
  double x = std::fmod(lon + 180.0, 360.0);
  if (x < 0) x += 360.0;
  return x - 180.0;
}

void MapView::setSize(const QSizeF& s) {
  size_ = s;
  clampCentre();
}

void MapView::fitWorld(double lon_deg) {
  lat0_ = 0.0;
  lon0_ = wrapLon_deg(lon_deg);
  dpp_ = std::clamp(180.0 / std::max(1.0, size_.height()), kMinZoomDegPerPx, kMaxZoomDegPerPx);
}

void MapView::setCentre(double lat, double lon) {
  lat0_ = lat;
  lon0_ = wrapLon_deg(lon);
  clampCentre();
}

QPointF MapView::toScreen(double lat, double lon) const {
  return {size_.width() / 2 + (lon - lon0_) / dpp_, size_.height() / 2 - (lat - lat0_) / dpp_};
}

GeoDeg MapView::toGeo(const QPointF& p) const {
  return {lat0_ - (p.y() - size_.height() / 2) * dpp_,
          wrapLon_deg(lon0_ + (p.x() - size_.width() / 2) * dpp_)};
}

std::vector<double> MapView::wrapOffsets(double lo, double hi) const {
  const double half = size_.width() / 2 * dpp_;
  const double vlo = lon0_ - half, vhi = lon0_ + half;
  std::vector<double> out;
  const int kmin = static_cast<int>(std::floor((vlo - hi) / 360.0));
  const int kmax = static_cast<int>(std::ceil((vhi - lo) / 360.0));
  for (int k = kmin; k <= kmax; ++k)
    if (hi + 360.0 * k >= vlo && lo + 360.0 * k <= vhi) out.push_back(360.0 * k);
  return out;
}

void MapView::zoomAt(const QPointF& anchor, double factor) {
  const double lat = lat0_ - (anchor.y() - size_.height() / 2) * dpp_;
  const double lon = lon0_ + (anchor.x() - size_.width() / 2) * dpp_;
  dpp_ = std::clamp(dpp_ * factor, kMinZoomDegPerPx, kMaxZoomDegPerPx);
  lat0_ = lat + (anchor.y() - size_.height() / 2) * dpp_;
  lon0_ = wrapLon_deg(lon - (anchor.x() - size_.width() / 2) * dpp_);
  clampCentre();
}

void MapView::panBy(const QPointF& d) {
  lon0_ = wrapLon_deg(lon0_ - d.x() * dpp_);
  lat0_ += d.y() * dpp_;
  clampCentre();
}

void MapView::clampCentre() {
  // Keep the poles from leaving a gap larger than half the view.
  const double halfH = size_.height() / 2 * dpp_;
  const double lim = std::max(0.0, 90.0 - std::min(halfH, 90.0) + std::min(halfH, 90.0) / 2);
  lat0_ = std::clamp(lat0_, -lim, lim);
}

}  // namespace vizir::ui
