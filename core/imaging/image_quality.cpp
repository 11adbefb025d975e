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

double worseSmear_px(double a_px, double b_px) {
  if (std::isnan(a_px) || std::isnan(b_px)) return std::numeric_limits<double>::quiet_NaN();
  return std::max(a_px, b_px);
}

const char* verdictName(SmearVerdict v) {
  switch (v) {
    case SmearVerdict::Pass: return "pass";
    case SmearVerdict::Marginal: return "marginal";
    default: return "fail";
  }
}

int zoneIndex(const Camera& camera, int array, int zone) {
  int i = 0;
  for (int a = 0; a < array; ++a) i += camera.arrays.at(a).zones;
  return i + zone;
}

std::vector<double> commandedLineSpeeds(const Ellipsoid& earth, const Camera& camera,
                                        const CameraPose& commanded, double height_m) {
  std::vector<double> out;
  for (const DetectorArray& a : camera.arrays)
    for (int k = 0; k < a.zones; ++k) {
      const auto c = imvAt(earth, commanded, a.zoneCentre(k), camera.focal_length_m, height_m);
      out.push_back(c ? c->vx_m_s : std::numeric_limits<double>::quiet_NaN());
    }
  return out;
}

std::optional<ZoneQuality> zoneQuality(const Ellipsoid& earth, const Camera& camera,
                                       const CameraPose& pose, int array, int zone,
                                       double height_m, double line_speed_m_s) {
  if (std::isnan(line_speed_m_s)) return std::nullopt;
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
  q.line_speed_m_s = line_speed_m_s;
  q.line_rate_hz = line_speed_m_s / camera.pixel_m;
  q.long_centre_m_s = c->vx_m_s - line_speed_m_s;
  q.long_left_m_s = l->vx_m_s - line_speed_m_s;
  q.long_right_m_s = r->vx_m_s - line_speed_m_s;
  q.trans_max_m_s = std::max({std::abs(c->vz_m_s), std::abs(l->vz_m_s), std::abs(r->vz_m_s)});
  const double worst = std::max({std::abs(q.long_centre_m_s), std::abs(q.long_left_m_s),
                                 std::abs(q.long_right_m_s), q.trans_max_m_s});
  q.smear_px = camera.smear_px(worst, line_speed_m_s);
  q.verdict = smearVerdict(q.smear_px);
  return q;
}

ImageQuality imageQuality(const Ellipsoid& earth, const Camera& camera, const CameraPose& pose,
                          double height_m, const std::vector<double>& line_speeds_m_s) {
  ImageQuality out;
  int i = 0;
  for (int a = 0; a < static_cast<int>(camera.arrays.size()); ++a)
    for (int k = 0; k < camera.arrays[a].zones; ++k, ++i) {
      const double v_line = i < static_cast<int>(line_speeds_m_s.size())
                                ? line_speeds_m_s[i]
                                : std::numeric_limits<double>::quiet_NaN();
      const auto q = zoneQuality(earth, camera, pose, a, k, height_m, v_line);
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
