#include "core/imaging/camera.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vizir {

FocalPoint DetectorArray::zoneCentre(int k) const {
  const double width = 2.0 * half_length_m / zones;
  return {centre.x_m, centre.z_m - half_length_m + (k + 0.5) * width};
}

std::pair<FocalPoint, FocalPoint> DetectorArray::zoneEdges(int k) const {
  const double width = 2.0 * half_length_m / zones;
  const double z0 = centre.z_m - half_length_m + k * width;
  return {{centre.x_m, z0}, {centre.x_m, z0 + width}};
}

int DetectorArray::zoneOf(const FocalPoint& fp) const {
  const double u = (fp.z_m - (centre.z_m - half_length_m)) / (2.0 * half_length_m) * zones;
  return std::clamp(static_cast<int>(std::floor(u)), 0, zones - 1);
}

double Camera::smear_px(double residual_m_s, double line_speed_m_s) const {
  if (!(line_speed_m_s > 0.0)) return std::isnan(line_speed_m_s) ? line_speed_m_s : std::numeric_limits<double>::infinity();
  return std::abs(residual_m_s) * tdi_stages / line_speed_m_s;
}

Camera Camera::fromSpec(const CameraSpec& spec) {
  Camera c;
  c.focal_length_m = spec.focal_length_m;
  c.image_speed_m_s = spec.image_speed_mm_s * 1e-3;
  c.pixel_m = spec.pixel_um * 1e-6;
  c.tdi_stages = spec.tdi_stages;
  for (size_t i = 0; i < spec.arrays.size(); ++i) {
    const DetectorArraySpec& a = spec.arrays[i];
    DetectorArray d;
    d.name = a.name.empty() ? "array " + std::to_string(i) : a.name;
    d.centre = {a.x_mm * 1e-3, a.z_mm * 1e-3};
    d.half_length_m = a.half_length_mm * 1e-3;
    d.zones = a.zones;
    c.arrays.push_back(d);
  }
  return c;
}

}  // namespace vizir
