#include "ui/panels/mission_parameters_tree.hpp"

#include <QFont>
#include <QHeaderView>
#include <QStringList>

#include "ui/util/display_format.hpp"
#include "ui/util/mission_names.hpp"

namespace vizir::ui {

namespace {

QString num(double v) { return formatNumber(v); }
QString withUnit(double v, const char* unit) { return formatWithUnit(v, unit); }
QString vec3(const Vec3d& v, const char* unit) { return formatVec3(v, unit); }
QString mat3(const Mat3d& m, const char* unit) { return formatMat3(m, unit); }
QString yesNo(bool b) { return b ? QStringLiteral("yes") : QStringLiteral("no"); }

QTreeWidgetItem* row(QTreeWidgetItem* parent, const QString& key, const QString& value) {
  auto* it = new QTreeWidgetItem(parent, QStringList{key, value});
  it->setToolTip(1, value);
  return it;
}

QTreeWidgetItem* section(QTreeWidget* tree, const QString& title, const QString& value = {}) {
  auto* it = new QTreeWidgetItem(tree, QStringList{title, value});
  QFont f = it->font(0);
  f.setBold(true);
  it->setFont(0, f);
  it->setFont(1, f);
  return it;
}

}  // namespace

MissionParametersTree::MissionParametersTree(QWidget* parent) : QTreeWidget(parent) {
  setObjectName(QStringLiteral("missionParametersTree"));
  setColumnCount(2);
  setHeaderLabels({tr("Property"), tr("Value")});
  setAlternatingRowColors(true);
  setUniformRowHeights(true);
  setEditTriggers(QAbstractItemView::NoEditTriggers);
  header()->setStretchLastSection(true);
}

void MissionParametersTree::fill(const Mission& m) {
  setUpdatesEnabled(false);
  clear();

  auto* g = section(this, tr("General"));
  row(g, tr("Format"), QString::fromStdString(m.format));
  row(g, tr("Epoch (UTC)"), QString::fromStdString(m.epoch_utc));
  row(g, tr("Ellipsoid"), ellipsoidName(m.ellipsoid));

  const OrbitSpec& o = m.orbit;
  auto* orb = section(this, tr("Orbit"), orbitKindName(o.kind));
  switch (o.kind) {
    case OrbitKind::Circular:
      row(orb, tr("Altitude"), withUnit(o.altitude_km, "km"));
      row(orb, tr("Inclination"), withUnit(o.inclination_deg, "deg"));
      row(orb, tr("RAAN"), withUnit(o.raan_deg, "deg"));
      row(orb, tr("Argument of latitude"), withUnit(o.arg_latitude_deg, "deg"));
      break;
    case OrbitKind::Keplerian:
      row(orb, tr("Semi-major axis"), withUnit(o.a_km, "km"));
      row(orb, tr("Eccentricity"), num(o.e));
      row(orb, tr("Inclination"), withUnit(o.inclination_deg, "deg"));
      row(orb, tr("RAAN"), withUnit(o.raan_deg, "deg"));
      row(orb, tr("Argument of perigee"), withUnit(o.arg_perigee_deg, "deg"));
      row(orb, tr("True anomaly"), withUnit(o.true_anomaly_deg, "deg"));
      break;
    case OrbitKind::SunSynchronous:
      row(orb, tr("Altitude"), withUnit(o.altitude_km, "km"));
      row(orb, tr("LTAN"), withUnit(o.ltan_h, "h"));
      row(orb, tr("Argument of latitude"), withUnit(o.arg_latitude_deg, "deg"));
      break;
    case OrbitKind::Tle:
      row(orb, tr("TLE line 1"), QString::fromStdString(o.tle_line1));
      row(orb, tr("TLE line 2"), QString::fromStdString(o.tle_line2));
      break;
    case OrbitKind::Ephemeris:
      row(orb, tr("Ephemeris file"), QString::fromStdString(o.ephemeris_file));
      break;
  }
  if (o.kind == OrbitKind::Tle)
    row(orb, tr("Perturbations"), tr("SGP4/SDP4 (drag, zonal harmonics, Sun and Moon)"));
  else if (o.kind != OrbitKind::Ephemeris)
    row(orb, tr("Perturbations"), o.j2 ? QStringLiteral("J2") : tr("none (two-body)"));

  const CameraSpec& c = m.camera;
  auto* cam = section(this, tr("Camera"));
  row(cam, tr("Focal length"), withUnit(c.focal_length_m, "m"));
  row(cam, tr("Image speed V*"), withUnit(c.image_speed_mm_s, "mm/s"));
  row(cam, tr("Pixel"), withUnit(c.pixel_um, "µm"));
  row(cam, tr("TDI stages"), QString::number(c.tdi_stages));
  const auto& q = c.mount_quat_cam_from_body;
  row(cam, tr("Mount q_cam_from_body"),
      QStringLiteral("(%1, %2, %3, %4)").arg(num(q[0]), num(q[1]), num(q[2]), num(q[3])));
  auto* arrays = row(cam, tr("Detector arrays"), QString::number(c.arrays.size()));
  for (std::size_t i = 0; i < c.arrays.size(); ++i) {
    const DetectorArraySpec& a = c.arrays[i];
    const QString label = a.name.empty() ? QString::number(i)
                                         : QStringLiteral("%1: %2").arg(i).arg(QString::fromStdString(a.name));
    row(arrays, label,
        tr("x %1 mm, z %2 mm, half-length %3 mm, %4")
            .arg(num(a.x_mm), num(a.z_mm), num(a.half_length_mm),
                 a.zones == 1 ? tr("1 zone") : tr("%1 zones").arg(a.zones)));
  }

  const SpacecraftSpec& sc = m.spacecraft;
  auto* craft = section(this, tr("Spacecraft"));
  row(craft, tr("Inertia"), mat3(sc.inertia_kg_m2, "kg·m²"));
  row(craft, tr("Max torque"), withUnit(sc.max_torque_N_m, "N·m"));
  row(craft, tr("Min torque"), withUnit(sc.min_torque_N_m, "N·m"));
  row(craft, tr("Max rate"), sc.max_rate_deg_s ? withUnit(*sc.max_rate_deg_s, "deg/s") : tr("unlimited"));
  if (sc.wheels) {
    auto* w = row(craft, tr("Reaction wheels"), QString::number(sc.wheels->axes_body.size()));
    row(w, tr("Max torque"), withUnit(sc.wheels->max_torque_N_m, "N·m"));
    row(w, tr("Max momentum"), withUnit(sc.wheels->max_momentum_N_m_s, "N·m·s"));
    for (std::size_t i = 0; i < sc.wheels->axes_body.size(); ++i)
      row(w, tr("Axis %1").arg(i), vec3(sc.wheels->axes_body[i], "(body)"));
  } else {
    row(craft, tr("Reaction wheels"), tr("none"));
  }
  if (sc.drag) {
    auto* d = row(craft, tr("Drag"), tr("Cd %1").arg(num(sc.drag->cd)));
    row(d, tr("Area"), withUnit(sc.drag->area_m2, "m²"));
    row(d, tr("Centre of pressure offset"), vec3(sc.drag->cp_offset_m, "m"));
  } else {
    row(craft, tr("Drag"), tr("not modelled"));
  }
  row(craft, tr("Residual dipole"), vec3(sc.residual_dipole_A_m2, "A·m²"));

  const ControllerSpec& k = m.controller;
  auto* ctl = section(this, tr("Controller"), QString::fromStdString(k.kind));
  if (k.k_a_N_m) row(ctl, tr("k_a"), withUnit(*k.k_a_N_m, "N·m"));
  if (k.k_w_N_m_s) row(ctl, tr("k_w"), withUnit(*k.k_w_N_m_s, "N·m·s"));
  if (k.bandwidth_hz) row(ctl, tr("Bandwidth"), withUnit(*k.bandwidth_hz, "Hz"));
  if (k.damping) row(ctl, tr("Damping"), num(*k.damping));
  row(ctl, tr("Period"), withUnit(k.period_s, "s"));

  const DisturbancesSpec& ds = m.disturbances;
  auto* dist = section(this, tr("Disturbances"));
  row(dist, tr("Gravity gradient"), yesNo(ds.gravity_gradient));
  row(dist, tr("Aerodynamic"), yesNo(ds.aerodynamic));
  row(dist, tr("Magnetic"), yesNo(ds.magnetic));
  row(dist, tr("Inertia error"), mat3(ds.inertia_error_kg_m2, "kg·m²"));

  const SimulationSpec& sim = m.simulation;
  auto* simu = section(this, tr("Simulation"));
  row(simu, tr("Step"), withUnit(sim.step_s, "s"));
  row(simu, tr("Initial attitude error"), vec3(sim.initial_attitude_error_deg, "deg"));
  row(simu, tr("Initial rate error"), vec3(sim.initial_rate_error_deg_s, "deg/s"));

  expandAll();
  resizeColumnToContents(0);
  setColumnWidth(0, columnWidth(0) + 24);
  setCurrentIndex(QModelIndex());
  setUpdatesEnabled(true);
}

}  // namespace vizir::ui
