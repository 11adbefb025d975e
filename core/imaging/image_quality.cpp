#include "core/imaging/image_quality.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vizir {

SmearVerdict smearVerdict(double smear_px) {
  if (smear_px <= kSmearPass_px) return SmearVerdict::Pass;
  if (smear_px <= kSmearLimit_px) return SmearVerdict::Marginal;
  return SmearVerdict::Fail;
}

const char* verdictName(SmearVerdict v) {
  switch (v) {
    case SmearVerdict::Pass: return "pass";
    case SmearVerdict::Marginal: return "marginal";
    default: return "fail";
  }
}

std::optional<ZoneQuality> zoneQuality(const Ellipsoid& earth, const Camera& camera,
                                       const CameraPose& pose, int array, int zone,
                                       double height_m) {
  const DetectorArray& a = camera.arrays.at(array);
  const auto [left, right] = a.zoneEdges(zone);
  const double f = camera.focal_length_m;
  const auto c = imvAt(earth, pose, a.zoneCentre(zone), f, height_m);
  const auto l = imvAt(earth, pose, left, f, height_m);
  const auto r = imvAt(earth, pose, right, f, height_m);
  if (!c || !l || !r) return std::nullopt;
  ZoneQuality q;
  q.array = array;
  q.zone = zone;
  q.line_speed_m_s = c->vx_m_s;
  q.line_rate_hz = c->vx_m_s / camera.pixel_m;
  q.long_left_m_s = l->vx_m_s - c->vx_m_s;
  q.long_right_m_s = r->vx_m_s - c->vx_m_s;
  q.trans_max_m_s = std::max({std::abs(c->vz_m_s), std::abs(l->vz_m_s), std::abs(r->vz_m_s)});
  const double worst = std::max({std::abs(q.long_left_m_s), std::abs(q.long_right_m_s), q.trans_max_m_s});
  q.smear_px = q.line_speed_m_s > 0.0 ? worst * camera.tdi_stages / q.line_speed_m_s
                                      : std::numeric_limits<double>::infinity();
  q.verdict = smearVerdict(q.smear_px);
  return q;
}

ImageQuality imageQuality(const Ellipsoid& earth, const Camera& camera, const CameraPose& pose,
                          double height_m) {
  ImageQuality out;
  for (int a = 0; a < static_cast<int>(camera.arrays.size()); ++a)
    for (int k = 0; k < camera.arrays[a].zones; ++k) {
      const auto q = zoneQuality(earth, camera, pose, a, k, height_m);
      if (!q) {
        out.complete = false;
        continue;
      }
      out.zones.push_back(*q);
      out.smear_max_px = std::max(out.smear_max_px, q->smear_px);
    }
  if (!out.complete) out.smear_max_px = std::numeric_limits<double>::quiet_NaN();
  out.verdict = out.complete ? smearVerdict(out.smear_max_px) : SmearVerdict::Fail;
  return out;
}

}  // namespace vizir
