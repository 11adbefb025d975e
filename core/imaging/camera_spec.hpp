// The camera as the scenario gives it (doc/formats.md §2 "camera"), in the file's units. It lives
// with the imaging code that reads it (Camera::fromSpec, core/imaging/camera.hpp); the scenario
// (core/mission/mission.hpp) holds one.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace vizir {

/// A working part of a detector array in the focal plane (002 §1.3): centre (x, z), half-length
/// along z (the array's rows run across the image motion), optional compensation zones (002 §4.2).
struct DetectorArraySpec {
  double x_mm = 0.0;
  double z_mm = 0.0;
  double half_length_mm = 72.9;
  int zones = 1;
  std::string name;
};

struct CameraSpec {
  double focal_length_m = 6.0;
  double image_speed_mm_s = 50.0;  ///< required longitudinal image speed V*, a magnitude
  double pixel_um = 9.0;
  int tdi_stages = 128;
  std::vector<DetectorArraySpec> arrays{DetectorArraySpec{}};
  std::array<double, 4> mount_quat_cam_from_body{1.0, 0.0, 0.0, 0.0};  ///< (w, x, y, z)
};

}  // namespace vizir
