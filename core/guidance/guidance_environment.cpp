#include "core/guidance/guidance_environment.hpp"

#include "core/frames/eci_ecef.hpp"
#include "core/frames/orbital_frame.hpp"
#include "core/orbit/make_ephemeris.hpp"
#include "core/time/utc_time.hpp"
#include "core/util/errors.hpp"

namespace vizir {
namespace {

MissionClock clockOf(const Mission& m) {
  const auto cal = parseUtcIso8601(m.epoch_utc);
  if (!cal) throw InputError("epoch_utc: '" + m.epoch_utc + "' is not an ISO 8601 UTC time");
  return MissionClock(*utcToJulianDate(*cal));
}

}  // namespace

GuidanceEnvironment::GuidanceEnvironment(const Mission& mission, double t0_s, double t1_s,
                                         std::optional<Ellipsoid> earth)
    : clock_(clockOf(mission)),
      earth_(clock_),
      ellipsoid_(earth ? *earth : Ellipsoid::fromKind(mission.ellipsoid)),
      camera_(Camera::fromSpec(mission.camera)),
      ephemeris_(makeEphemeris(mission.orbit, clock_, t0_s, t1_s, mission.ellipsoid)) {
  earth_.prepare(t0_s - 60.0, t1_s + 60.0);
}

SpacecraftSample GuidanceEnvironment::at(double t_s) const {
  SpacecraftSample s;
  s.t_s = t_s;
  s.eci = ephemeris_->stateAt(t_s);
  s.R_ecef_from_eci = earth_.R_ecef_from_eci(t_s);
  s.ecef = eciToEcef(s.eci, s.R_ecef_from_eci);
  s.R_orbital_from_eci = R_orbital_from_frame(s.eci.r_m, s.eci.v_m_s);
  const Eigen::Vector3d x_o = s.R_orbital_from_eci.row(0).transpose();
  const Eigen::Vector3d y_o = s.R_orbital_from_eci.row(1).transpose();
  const Eigen::Vector3d z_o = s.R_orbital_from_eci.row(2).transpose();
  const Eigen::Vector3d h = s.eci.r_m.cross(s.eci.v_m_s);
  s.w_orbital_eci_rad_s = -(s.eci.v_m_s.dot(x_o) / s.eci.r_m.norm()) * z_o -
                          (s.eci.r_m.cross(s.eci.a_m_s2).dot(x_o) / h.norm()) * y_o;
  return s;
}

}  // namespace vizir
