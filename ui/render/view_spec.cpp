#include "ui/render/view_spec.hpp"

namespace vizir::render {
namespace {
Eigen::Vector3d toEigen(const Vec3d& v) { return {v[0], v[1], v[2]}; }
Vec3d toArray(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
}  // namespace

ViewKind toRenderKind(vizir::ViewKind k) {
  switch (k) {
    case vizir::ViewKind::Orbit: return ViewKind::Orbit;
    case vizir::ViewKind::Chase: return ViewKind::Chase;
    case vizir::ViewKind::Sensor: return ViewKind::Sensor;
    case vizir::ViewKind::Free: return ViewKind::Free;
  }
  return ViewKind::Orbit;
}

vizir::ViewKind toSpecKind(ViewKind k) {
  switch (k) {
    case ViewKind::Orbit: return vizir::ViewKind::Orbit;
    case ViewKind::Chase: return vizir::ViewKind::Chase;
    case ViewKind::Sensor: return vizir::ViewKind::Sensor;
    case ViewKind::Free: return vizir::ViewKind::Free;
  }
  return vizir::ViewKind::Orbit;
}

ViewSettings toViewSettings(const ViewSpec& s) {
  ViewSettings v;
  v.kind = toRenderKind(s.kind);
  v.distance_m = s.distance_m;
  v.azimuth_deg = s.azimuth_deg;
  v.elevation_deg = s.elevation_deg;
  v.fov_deg = s.fov_deg;
  v.sensor_fov_deg = s.sensor_fov_deg;
  v.satellite_scale_m = s.satellite_scale_m;
  v.free_eye_eci_m = toEigen(s.free_eye_eci_m);
  v.free_centre_eci_m = toEigen(s.free_centre_eci_m);
  v.free_up_eci = toEigen(s.free_up_eci);
  return v;
}

ViewSpec toViewSpec(const ViewSettings& v) {
  ViewSpec s = defaultViewSpec(toSpecKind(v.kind));
  s.distance_m = v.distance_m;
  s.azimuth_deg = v.azimuth_deg;
  s.elevation_deg = v.elevation_deg;
  s.fov_deg = v.fov_deg;
  s.sensor_fov_deg = v.sensor_fov_deg;
  s.satellite_scale_m = v.satellite_scale_m;
  if (v.kind == ViewKind::Free) {
    s.free_eye_eci_m = toArray(v.free_eye_eci_m);
    s.free_centre_eci_m = toArray(v.free_centre_eci_m);
    s.free_up_eci = toArray(v.free_up_eci);
  }
  return s;
}

ViewSettings viewSettingsOf(const Mission& m) {
  return toViewSettings(m.view.value_or(defaultViewSpec(vizir::ViewKind::Orbit)));
}

std::optional<ViewSettings> withKind(const ViewSettings& own, ViewKind kind) {
  if (kind == own.kind) return own;
  if (kind == ViewKind::Free) return std::nullopt;
  return toViewSettings(defaultViewSpec(toSpecKind(kind)));
}

}  // namespace vizir::render
