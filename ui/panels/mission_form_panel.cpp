#include "ui/panels/mission_form_panel.hpp"

#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHeaderView>
#include <QLabel>
#include <QScrollArea>
#include <QTableWidget>
#include <QVBoxLayout>

#include "core/mission/mission_json.hpp"
#include "ui/document/mission_document.hpp"
#include "ui/document/replace_mission_command.hpp"
#include "ui/panels/orbit_source_form.hpp"
#include "ui/util/field_problems.hpp"

namespace vizir::ui {
namespace {

struct Spec {
  const char* path;
  const char* label;
  const char* unit;
  double lo, hi;
  int decimals;
  std::function<double(const Mission&)> get;
  std::function<void(Mission&, double)> set;
};

#define VIZIR_FIELD(expr) [](const Mission& m) { return double(m.expr); }, [](Mission& m, double v) { m.expr = v; }

const std::vector<std::pair<const char*, std::vector<Spec>>>& sections() {
  static const std::vector<std::pair<const char*, std::vector<Spec>>> s = {
      {"/orbit",
       {{"/orbit/altitude_km", "Altitude", " km", -1e5, 1e6, 3, VIZIR_FIELD(orbit.altitude_km)},
        {"/orbit/inclination_deg", "Inclination", " deg", -360, 360, 4, VIZIR_FIELD(orbit.inclination_deg)},
        {"/orbit/raan_deg", "RAAN", " deg", -720, 720, 4, VIZIR_FIELD(orbit.raan_deg)},
        {"/orbit/arg_latitude_deg", "Argument of latitude", " deg", -720, 720, 4,
         VIZIR_FIELD(orbit.arg_latitude_deg)},
        {"/orbit/ltan_h", "LTAN (sun-synchronous)", " h", -48, 48, 3, VIZIR_FIELD(orbit.ltan_h)}}},
      {"/spacecraft",
       {{"/spacecraft/max_torque_N_m", "Max torque", " N·m", -1, 100, 6, VIZIR_FIELD(spacecraft.max_torque_N_m)},
        {"/spacecraft/min_torque_N_m", "Min torque", " N·m", -1, 100, 8, VIZIR_FIELD(spacecraft.min_torque_N_m)},
        {"/spacecraft/max_off_nadir_deg", "Max off-nadir", " deg", -180, 180, 2,
         VIZIR_FIELD(spacecraft.max_off_nadir_deg)}}},
      {"/camera",
       {{"/camera/focal_length_m", "Focal length", " m", -100, 100, 4, VIZIR_FIELD(camera.focal_length_m)},
        {"/camera/image_speed_mm_s", "Image speed V*", " mm/s", -1e4, 1e4, 3, VIZIR_FIELD(camera.image_speed_mm_s)},
        {"/camera/pixel_um", "Pixel", " µm", -1e3, 1e3, 3, VIZIR_FIELD(camera.pixel_um)},
        {"/camera/tdi_stages", "TDI stages", "", -1e4, 1e5, 0,
         [](const Mission& m) { return double(m.camera.tdi_stages); },
         [](Mission& m, double v) { m.camera.tdi_stages = static_cast<int>(std::lround(v)); }}}},
      {"/controller",
       {{"/controller/bandwidth_hz", "Bandwidth", " Hz", -10, 100, 4,
         [](const Mission& m) { return m.controller.bandwidth_hz.value_or(kDefaultControllerBandwidth_hz); },
         [](Mission& m, double v) {
           m.controller.bandwidth_hz = v;
           m.controller.damping = m.controller.damping.value_or(kDefaultControllerDamping);
           m.controller.k_a_N_m.reset();
           m.controller.k_w_N_m_s.reset();
         }},
        {"/controller/damping", "Damping", "", -10, 100, 3,
         [](const Mission& m) { return m.controller.damping.value_or(kDefaultControllerDamping); },
         [](Mission& m, double v) {
           m.controller.damping = v;
           m.controller.bandwidth_hz = m.controller.bandwidth_hz.value_or(kDefaultControllerBandwidth_hz);
           m.controller.k_a_N_m.reset();
           m.controller.k_w_N_m_s.reset();
         }},
        {"/controller/period_s", "Period", " s", -10, 100, 4, VIZIR_FIELD(controller.period_s)}}}};
  return s;
}

#undef VIZIR_FIELD

const char* sectionTitle(const QString& s) {
  if (s == QLatin1String("/orbit")) return "Orbit";
  if (s == QLatin1String("/spacecraft")) return "Spacecraft";
  if (s == QLatin1String("/camera")) return "Camera and arrays";
  return "Controller (gains from bandwidth and damping)";
}

}  // namespace

MissionFormPanel::MissionFormPanel(MissionDocument* doc, QWidget* parent)
    : QWidget(parent), doc_(doc) {
  setObjectName(QStringLiteral("missionForms"));
  auto* inner = new QWidget;
  auto* col = new QVBoxLayout(inner);
  for (const auto& [section, specs] : sections()) {
    auto* box = new QGroupBox(tr(sectionTitle(QString::fromLatin1(section))), inner);
    auto* form = new QFormLayout(box);
    const bool orbit = QString::fromLatin1(section) == QLatin1String("/orbit");
    if (orbit) {  // the kind, and a TLE's lines or an ephemeris file: orbit_source_form.hpp
      orbit_source_ = new OrbitSourceForm(doc_, box);
      form->addRow(orbit_source_);
    }
    for (const Spec& s : specs) {
      Field f{QString::fromLatin1(s.path), s.get, s.set, new QDoubleSpinBox(box)};
      f.box->setObjectName(f.path);
      f.box->setRange(s.lo, s.hi);
      f.box->setDecimals(s.decimals);
      f.box->setSuffix(QString::fromUtf8(s.unit));
      f.box->setKeyboardTracking(false);
      form->addRow(tr(s.label), f.box);
      fields_.push_back(f);
    }
    if (orbit) {  // the number fields are the analytic kinds'
      auto show = [this, form](bool analytic) {
        for (const Field& f : fields_)
          if (f.path.startsWith(QLatin1String("/orbit/"))) form->setRowVisible(f.box, analytic);
      };
      connect(orbit_source_, &OrbitSourceForm::analyticChanged, this, show);
      show(doc_->mission().orbit.kind != OrbitKind::Tle && doc_->mission().orbit.kind != OrbitKind::Ephemeris);
    }
    if (QString::fromLatin1(section) == QLatin1String("/camera")) {
      arrays_ = new QTableWidget(0, 3, box);
      arrays_->setObjectName(QStringLiteral("arraysTable"));
      arrays_->setHorizontalHeaderLabels({tr("x, mm"), tr("z, mm"), tr("half-length, mm")});
      arrays_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
      arrays_->setMinimumHeight(90);
      form->addRow(tr("Arrays"), arrays_);
      connect(arrays_, &QTableWidget::itemChanged, this, [this] { commitArrays(); });
    }
    auto* problems = new QLabel(box);
    problems->setWordWrap(true);
    problems->setStyleSheet(QStringLiteral("color: #c00000"));
    form->addRow(problems);
    problems_.emplace_back(QString::fromLatin1(section), problems);
    col->addWidget(box);
  }
  col->addStretch(1);
  for (const Field& f : fields_) {
    connect(f.box, &QDoubleSpinBox::valueChanged, this, [this, path = f.path] {
      for (const Field& g : fields_)
        if (g.path == path) commit(g);
    });
    // Flagged at the field while it is typed, with what the value would get from the validator.
    checkWhileTyping(f.box, [this, f](double v) {
      Mission m = doc_->mission();
      f.set(m, v);
      return problemsAt(validateMission(m, "mission"), f.path);
    });
  }
  auto* scroll = new QScrollArea(this);
  scroll->setWidget(inner);
  scroll->setWidgetResizable(true);
  auto* outer = new QVBoxLayout(this);
  outer->setContentsMargins(0, 0, 0, 0);
  outer->addWidget(scroll);
  connect(doc_, &MissionDocument::missionChanged, this, &MissionFormPanel::refresh);
  refresh();
}

QDoubleSpinBox* MissionFormPanel::field(const QString& path) const {
  for (const Field& f : fields_)
    if (f.path == path) return f.box;
  return nullptr;
}

QLabel* MissionFormPanel::problems(const QString& section) const {
  for (const auto& [s, l] : problems_)
    if (s == section) return l;
  return nullptr;
}

void MissionFormPanel::refresh() {
  const Mission& m = doc_->mission();
  filling_ = true;
  for (const Field& f : fields_) f.box->setValue(f.get(m));
  arrays_->setRowCount(static_cast<int>(m.camera.arrays.size()));
  QStringList names;
  for (int i = 0; i < static_cast<int>(m.camera.arrays.size()); ++i) {
    const DetectorArraySpec& a = m.camera.arrays[i];
    const double v[3] = {a.x_mm, a.z_mm, a.half_length_mm};
    for (int c = 0; c < 3; ++c) arrays_->setItem(i, c, new QTableWidgetItem(QString::number(v[c], 'g', 10)));
    names << QStringLiteral("%1 %2").arg(i).arg(QString::fromStdString(a.name));
  }
  arrays_->setVerticalHeaderLabels(names);
  filling_ = false;
  const std::vector<std::string> msgs = validateMission(m, "mission");
  for (const auto& [section, label] : problems_) {
    QStringList lines;
    for (const std::string& msg : msgs) {
      const QString q = QString::fromStdString(msg);
      if (q.contains(QStringLiteral(": ") + section + QChar('/')) || q.contains(QStringLiteral(": ") + section + QChar(':')))
        lines << q;
    }
    label->setText(lines.join(QChar('\n')));
    label->setVisible(!lines.isEmpty());
  }
}

void MissionFormPanel::commit(const Field& f) {
  if (filling_) return;
  Mission m = doc_->mission();
  const double before = f.get(m);
  f.set(m, f.box->value());
  if (f.get(m) == before && f.path != QLatin1String("/controller/bandwidth_hz") &&
      f.path != QLatin1String("/controller/damping"))
    return;
  doc_->undoStack()->push(new ReplaceMissionCommand(doc_, m, tr("Edit %1").arg(f.path)));
}

void MissionFormPanel::commitArrays() {
  if (filling_) return;
  Mission m = doc_->mission();
  for (int i = 0; i < arrays_->rowCount() && i < static_cast<int>(m.camera.arrays.size()); ++i) {
    double v[3];
    for (int c = 0; c < 3; ++c) {
      bool ok = false;
      v[c] = arrays_->item(i, c) ? arrays_->item(i, c)->text().toDouble(&ok) : 0.0;
      if (!ok) {
        refresh();  // not a number: back to the mission's value
        return;
      }
    }
    m.camera.arrays[i].x_mm = v[0];
    m.camera.arrays[i].z_mm = v[1];
    m.camera.arrays[i].half_length_mm = v[2];
  }
  doc_->undoStack()->push(new ReplaceMissionCommand(doc_, m, tr("Edit detector arrays")));
}

}  // namespace vizir::ui
