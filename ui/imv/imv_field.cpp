#include "ui/imv/imv_field.hpp"

#include <algorithm>
#include <cmath>

#include "core/imaging/image_quality.hpp"
#include "core/imaging/sight.hpp"

namespace vizir::ui {

double ImvField::maxSmearLong_px() const {
  double m = 0.0;
  for (const auto& a : arrays)
    for (const auto& c : a.cells)
      if (c.valid) m = std::max(m, c.smear_long_px);
  return m;
}

double ImvField::maxSmearTrans_px() const {
  double m = 0.0;
  for (const auto& a : arrays)
    for (const auto& c : a.cells)
      if (c.valid) m = std::max(m, c.smear_trans_px);
  return m;
}

ImvField imvFieldAt(const ComputeResult& r, double t_s, int cellsPerArray) {
  ImvField f;
  f.t_s = t_s;
  f.route = r.routeAt(t_s);
  if (f.route < 0) return f;
  const RouteOutcome& o = r.routes[f.route];
  const GuidanceSample s = o.sampleAt(t_s);
  const RouteGuidance& stretch = *o.stretchAt(t_s)->guidance;
  const CameraPose pose{s.ecef.r_m, s.ecef.v_m_s, s.q_cam_from_ecef.toRotationMatrix(),
                        s.w_cam_ecef_rad_s};
  const Camera& cam = o.plan->environment().camera();
  const Ellipsoid& earth = o.plan->environment().ellipsoid();
  const int n = std::max(2, cellsPerArray);
  for (int ai = 0; ai < static_cast<int>(cam.arrays.size()); ++ai) {
    const DetectorArray& arr = cam.arrays[ai];
    ImvArrayField a;
    a.name = QString::fromStdString(arr.name);
    a.x_mm = arr.centre.x_m * 1e3;
    a.z0_mm = arr.left().z_m * 1e3;
    a.z1_mm = arr.right().z_m * 1e3;
    for (int i = 0; i < n; ++i) {
      const FocalPoint fp{arr.centre.x_m, arr.left().z_m + (i + 0.5) * 2.0 * arr.half_length_m / n};
      ImvCell c;
      c.x_mm = fp.x_m * 1e3;
      c.z_mm = fp.z_m * 1e3;
      if (const auto v = imvAt(earth, pose, fp, cam.focal_length_m, stretch.height_m)) {
        const double v_line = s.line_speed_m_s.at(zoneIndex(cam, ai, arr.zoneOf(fp)));
        c.valid = !std::isnan(v_line);
        c.dvx_mm_s = (v->vx_m_s - cam.image_speed_m_s) * 1e3;
        c.vz_mm_s = v->vz_m_s * 1e3;
        c.line_speed_mm_s = v_line * 1e3;
        c.smear_long_px = cam.smear_px(v->vx_m_s - v_line, v_line);
        c.smear_trans_px = cam.smear_px(v->vz_m_s, v_line);
      }
      a.cells.push_back(c);
    }
    f.arrays.push_back(std::move(a));
  }
  return f;
}

}  // namespace vizir::ui
