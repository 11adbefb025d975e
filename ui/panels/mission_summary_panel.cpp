#include "ui/panels/mission_summary_panel.hpp"

#include <QFileInfo>
#include <QFont>
#include <QHeaderView>
#include <QLabel>
#include <QStringList>
#include <QTreeWidget>
#include <QVBoxLayout>

#include "ui/document/mission_document.hpp"
#include "ui/util/mission_names.hpp"

namespace vizir::ui {

namespace {

QString num(double v) { return QString::number(v, 'g', 12); }
QString withUnit(double v, const char* unit) { return num(v) + QChar(' ') + QLatin1String(unit); }
QString yesNo(bool b) { return b ? QStringLiteral("yes") : QStringLiteral("no"); }

QString vec3(const Vec3d& v, const char* unit) {
  return QStringLiteral("[%1, %2, %3] %4").arg(num(v[0]), num(v[1]), num(v[2]), QLatin1String(unit));
}

QString mat3(const Mat3d& m, const char* unit) {
  QStringList rows;
  for (const auto& r : m) rows << QStringLiteral("[%1, %2, %3]").arg(num(r[0]), num(r[1]), num(r[2]));
  return QStringLiteral("[%1] %2").arg(rows.join(QStringLiteral(", ")), QLatin1String(unit));
}

QString latLon(const LatLonDeg& p) {
  return QStringLiteral("%1°, %2°").arg(num(p.lat_deg), num(p.lon_deg));
}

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
  it->setFirstColumnSpanned(false);
  return it;
}

void addPoints(QTreeWidgetItem* parent, const QString& label, const std::vector<LatLonDeg>& pts) {
  auto* p = row(parent, label, QStringLiteral("%1 points (lat, lon)").arg(pts.size()));
  for (std::size_t i = 0; i < pts.size(); ++i) row(p, QString::number(i), latLon(pts[i]));
}

}  // namespace

MissionSummaryPanel::MissionSummaryPanel(MissionDocument* doc, QWidget* parent)
    : QWidget(parent), doc_(doc), title_(new QLabel(this)), tree_(new QTreeWidget(this)) {
  setObjectName(QStringLiteral("missionSummaryPanel"));
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(8, 8, 8, 8);
  QFont tf = title_->font();
  tf.setPointSizeF(tf.pointSizeF() * 1.25);
  tf.setBold(true);
  title_->setFont(tf);
  layout->addWidget(title_);
  tree_->setColumnCount(2);
  tree_->setHeaderLabels({tr("Property"), tr("Value")});
  tree_->setAlternatingRowColors(true);
  tree_->setUniformRowHeights(true);
  tree_->setSelectionMode(QAbstractItemView::SingleSelection);
  tree_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  tree_->header()->setSectionResizeMode(0, QHeaderView::Interactive);
  tree_->header()->setStretchLastSection(true);
  layout->addWidget(tree_);
  connect(doc_, &MissionDocument::missionChanged, this, &MissionSummaryPanel::refresh);
  connect(doc_, &MissionDocument::pathChanged, this, &MissionSummaryPanel::refresh);
  refresh();
}

QString MissionSummaryPanel::routeSummary(const RouteSpec& r) {
  const QString dot = QStringLiteral(" · ");
  QString s = routeKindName(r.kind) + dot + lawName(r.law) + dot + tr("start %1 s").arg(num(r.start_s));
  s += dot + (r.duration_s ? tr("duration %1 s").arg(num(*r.duration_s))
                           : tr("duration from length"));
  return s;
}

void MissionSummaryPanel::refresh() {
  title_->setText(tr("Mission summary — %1").arg(doc_->displayName()));
  fill(doc_->mission());
}

void MissionSummaryPanel::fill(const Mission& m) {
  tree_->setUpdatesEnabled(false);
  tree_->clear();

  auto* g = section(tree_, tr("General"));
  row(g, tr("Format"), QString::fromStdString(m.format));
  row(g, tr("Epoch (UTC)"), QString::fromStdString(m.epoch_utc));
  row(g, tr("Ellipsoid"), ellipsoidName(m.ellipsoid));

  const OrbitSpec& o = m.orbit;
  auto* orb = section(tree_, tr("Orbit"), orbitKindName(o.kind));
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
  }
  row(orb, tr("Perturbations"), o.j2 ? QStringLiteral("J2") : tr("none (two-body)"));

  const CameraSpec& c = m.camera;
  auto* cam = section(tree_, tr("Camera"));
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
                                         : QStringLiteral("%1 %2").arg(i).arg(QString::fromStdString(a.name));
    row(arrays, label,
        tr("x %1 mm, z %2 mm, half-length %3 mm, %4 zone(s)")
            .arg(num(a.x_mm), num(a.z_mm), num(a.half_length_mm))
            .arg(a.zones));
  }

  const SpacecraftSpec& sc = m.spacecraft;
  auto* craft = section(tree_, tr("Spacecraft"));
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
  auto* ctl = section(tree_, tr("Controller"), QString::fromStdString(k.kind));
  if (k.k_a_N_m) row(ctl, tr("k_a"), withUnit(*k.k_a_N_m, "N·m"));
  if (k.k_w_N_m_s) row(ctl, tr("k_w"), withUnit(*k.k_w_N_m_s, "N·m·s"));
  if (k.bandwidth_hz) row(ctl, tr("Bandwidth"), withUnit(*k.bandwidth_hz, "Hz"));
  if (k.damping) row(ctl, tr("Damping"), num(*k.damping));
  row(ctl, tr("Period"), withUnit(k.period_s, "s"));

  const DisturbancesSpec& ds = m.disturbances;
  auto* dist = section(tree_, tr("Disturbances"));
  row(dist, tr("Gravity gradient"), yesNo(ds.gravity_gradient));
  row(dist, tr("Aerodynamic"), yesNo(ds.aerodynamic));
  row(dist, tr("Magnetic"), yesNo(ds.magnetic));
  row(dist, tr("Inertia error"), mat3(ds.inertia_error_kg_m2, "kg·m²"));

  const SimulationSpec& sim = m.simulation;
  auto* simu = section(tree_, tr("Simulation"));
  row(simu, tr("Step"), withUnit(sim.step_s, "s"));
  row(simu, tr("Initial attitude error"), vec3(sim.initial_attitude_error_deg, "deg"));
  row(simu, tr("Initial rate error"), vec3(sim.initial_rate_error_deg_s, "deg/s"));

  auto* routes = section(tree_, tr("Routes"), tr("%n route(s)", nullptr, int(m.routes.size())));
  for (std::size_t i = 0; i < m.routes.size(); ++i) {
    const RouteSpec& r = m.routes[i];
    QString label = tr("Route %1").arg(i);
    if (!r.name.empty()) label += QStringLiteral(" “%1”").arg(QString::fromStdString(r.name));
    auto* ri = row(routes, label, routeSummary(r));
    row(ri, tr("Reference array"), QString::number(r.reference_array));
    switch (r.kind) {
      case RouteKind::Track:
        row(ri, tr("Start roll"), withUnit(r.start_roll_deg, "deg"));
        row(ri, tr("Start pitch"), withUnit(r.start_pitch_deg, "deg"));
        row(ri, tr("Start yaw"), r.start_yaw_deg ? withUnit(*r.start_yaw_deg, "deg") : tr("from the law"));
        break;
      case RouteKind::Orthodromic:
      case RouteKind::Curve:
        addPoints(ri, tr("Points"), r.points_deg);
        row(ri, tr("Height"), withUnit(r.height_m, "m"));
        break;
      case RouteKind::Area:
        addPoints(ri, tr("Polygon"), r.polygon_deg);
        row(ri, tr("Strip overlap"), num(r.strip_overlap));
        break;
      case RouteKind::Stereo:
        row(ri, tr("Target"), latLon(r.target_deg));
        row(ri, tr("Convergence"), withUnit(r.convergence_deg, "deg"));
        break;
    }
  }

  for (int i = 0; i < tree_->topLevelItemCount(); ++i) tree_->topLevelItem(i)->setExpanded(true);
  tree_->resizeColumnToContents(0);
  tree_->setColumnWidth(0, tree_->columnWidth(0) + 24);
  tree_->setUpdatesEnabled(true);
}

}  // namespace vizir::ui
