// The map's equirectangular projection and viewport: centre, scale (degrees per pixel), zoom about
// a point, pan. Longitude wraps: a point has a screen image every 360 degrees, and the painter
// draws every copy that meets the viewport.
#pragma once

#include <QPointF>
#include <QSizeF>
#include <vector>

namespace vizir::ui {

struct GeoDeg {
  double lat_deg = 0.0;
  double lon_deg = 0.0;  ///< in [-180, 180) from toGeo
};

class MapView {
 public:
  static constexpr double kMaxZoomDegPerPx = 1.0;
  static constexpr double kMinZoomDegPerPx = 0.0005;

  void setSize(const QSizeF& s);
  const QSizeF& size() const { return size_; }
  /// Pole to pole in view (longitudes wrap sideways), centred on the equator at `lon_deg`.
  void fitWorld(double lon_deg = 0.0);
  void setCentre(double lat_deg, double lon_deg);
  double centreLat_deg() const { return lat0_; }
  double centreLon_deg() const { return lon0_; }
  double degPerPx() const { return dpp_; }

  /// Screen point of (lat, lon) with lon taken as is (no wrapping: pass lon + k 360 for copies).
  QPointF toScreen(double lat_deg, double lon_deg) const;
  /// The geographic point under a screen point; longitude folded into [-180, 180).
  GeoDeg toGeo(const QPointF& p) const;
  /// Multiples of 360 to add to longitudes in [lon_min, lon_max] so every visible copy is drawn.
  std::vector<double> wrapOffsets(double lon_min_deg, double lon_max_deg) const;

  /// Multiplies the scale by `factor` (< 1 zooms in) keeping the point under `anchor` fixed.
  void zoomAt(const QPointF& anchor, double factor);
  /// Moves the map content by a screen displacement.
  void panBy(const QPointF& delta_px);

 private:
  void clampCentre();
  QSizeF size_{720, 360};
  double lat0_ = 0.0, lon0_ = 0.0;
  double dpp_ = 0.5;
};

/// Folds a longitude into [-180, 180).
double wrapLon_deg(double lon_deg);

}  // namespace vizir::ui
