// The 3D view's camera (doc/formats.md §2.10, the optional "view" section), saved with the
// mission: the one model of a view for the file, the window's 3D dock and the renderer
// (ui/render/camera_setup.hpp turns it into a camera). Units are the file's.
#pragma once

#include <array>
#include <optional>

namespace vizir {

/// The views: Earth-centred orbit, chase behind the satellite, through the sensor, free.
enum class ViewKind { Orbit, Chase, Sensor, Free };

constexpr double kDefaultChaseDistance_m = 2.5e6;  ///< a chase view's default distance_m

/// A view's camera. The free_* vectors (GCRF) are keys of a free view only.
struct ViewSpec {
  ViewKind kind = ViewKind::Orbit;
  double distance_m = 2.2e7;       ///< orbit: eye from the Earth's centre; chase: from the satellite
  double azimuth_deg = 0.0;        ///< orbit/chase: turn about the up axis
  double elevation_deg = 20.0;     ///< orbit: above the orbit plane; chase: behind and above
  double fov_deg = 40.0;           ///< across the picture's narrower side (orbit, chase, free)
  double sensor_fov_deg = 3.0;     ///< the sensor view's field, as fov_deg (covers the arrays)
  double satellite_scale_m = 3e5;  ///< size the satellite model is drawn at (not to scale)
  std::array<double, 3> free_eye_eci_m{3e7, 0.0, 0.0};
  std::array<double, 3> free_centre_eci_m{0.0, 0.0, 0.0};
  std::array<double, 3> free_up_eci{0.0, 0.0, 1.0};
};

inline bool operator==(const ViewSpec& a, const ViewSpec& b) {
  return a.kind == b.kind && a.distance_m == b.distance_m && a.azimuth_deg == b.azimuth_deg &&
         a.elevation_deg == b.elevation_deg && a.fov_deg == b.fov_deg &&
         a.sensor_fov_deg == b.sensor_fov_deg && a.satellite_scale_m == b.satellite_scale_m &&
         a.free_eye_eci_m == b.free_eye_eci_m && a.free_centre_eci_m == b.free_centre_eci_m &&
         a.free_up_eci == b.free_up_eci;
}
inline bool operator!=(const ViewSpec& a, const ViewSpec& b) { return !(a == b); }

/// The defaults of a view of kind `k`.
inline ViewSpec defaultViewSpec(ViewKind k) {
  ViewSpec v;
  v.kind = k;
  if (k == ViewKind::Chase) v.distance_m = kDefaultChaseDistance_m;
  return v;
}

/// The view as the file gives it back: a view other than free keeps no free camera (the file
/// has no free_* keys for it), so those fields take their defaults.
inline ViewSpec viewAsSaved(ViewSpec v) {
  if (v.kind != ViewKind::Free) {
    const ViewSpec d;
    v.free_eye_eci_m = d.free_eye_eci_m;
    v.free_centre_eci_m = d.free_centre_eci_m;
    v.free_up_eci = d.free_up_eci;
  }
  return v;
}

/// `own` with its kind replaced by `kind` (vizir-cli render --view): `own` itself when the kind
/// is its own, else the defaults of `kind`; nullopt for a free view asked of a view that is not
/// free (a free view needs its camera).
inline std::optional<ViewSpec> viewWithKind(const ViewSpec& own, ViewKind kind) {
  if (kind == own.kind) return own;
  if (kind == ViewKind::Free) return std::nullopt;
  return defaultViewSpec(kind);
}

}  // namespace vizir
