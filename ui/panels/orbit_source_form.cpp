#include "ui/panels/orbit_source_form.hpp"

#include <QComboBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFontDatabase>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QPushButton>

#include "core/mission/mission_json.hpp"
#include "core/mission/mission_names.hpp"
#include "core/telemetry/telemetry_file.hpp"
#include "ui/document/mission_document.hpp"
#include "ui/document/replace_mission_command.hpp"
#include "ui/util/field_problems.hpp"

namespace vizir::ui {
namespace {

const OrbitKind kKinds[] = {OrbitKind::Circular, OrbitKind::Keplerian, OrbitKind::SunSynchronous,
                            OrbitKind::Tle, OrbitKind::Ephemeris};

bool analytic(OrbitKind k) { return k != OrbitKind::Tle && k != OrbitKind::Ephemeris; }

QString fileFilters() {
  QStringList filters;
  for (const TelemetryFileFormat& f : telemetryFileFormats()) {
    if (f.name.find("AEM") != std::string::npos) continue;  // attitude only: not an orbit
    QStringList patterns;
    for (const std::string& p : f.patterns) patterns << QString::fromStdString(p);
    filters << QStringLiteral("%1 (%2)").arg(QString::fromStdString(f.name), patterns.join(QChar(' ')));
  }
  filters << QObject::tr("All files (*)");
  return filters.join(QStringLiteral(";;"));
}

}  // namespace

OrbitSourceForm::OrbitSourceForm(MissionDocument* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
  form_ = new QFormLayout(this);
  form_->setContentsMargins(0, 0, 0, 0);
  kind_ = new QComboBox(this);
  kind_->setObjectName(QStringLiteral("/orbit/kind"));
  for (OrbitKind k : kKinds) kind_->addItem(QString::fromLatin1(toString(k)), static_cast<int>(k));
  form_->addRow(tr("Kind"), kind_);

  const QFont mono = QFontDatabase::systemFont(QFontDatabase::FixedFont);
  auto line = [&](const char* path, const QString& tip) {
    auto* e = new QLineEdit(this);
    e->setObjectName(QString::fromLatin1(path));
    e->setFont(mono);
    e->setToolTip(tip);
    return e;
  };
  tle1_ = line("/orbit/tle_line1", tr("Line 1 of the two-line element set, 69 columns with its checksum"));
  tle2_ = line("/orbit/tle_line2", tr("Line 2 of the two-line element set, 69 columns with its checksum"));
  tle1_->setMinimumWidth(QFontMetrics(mono).horizontalAdvance(QString(70, QChar('0'))));
  form_->addRow(tr("TLE line 1"), tle1_);
  form_->addRow(tr("TLE line 2"), tle2_);
  file_ = line("/orbit/file", tr("A CCSDS OEM (KVN or XML) or a telemetry CSV, relative to the mission file's folder"));
  file_->setFont(font());
  browse_ = new QPushButton(tr("Browse..."), this);
  browse_->setObjectName(QStringLiteral("orbitFileBrowse"));
  file_row_ = new QWidget(this);
  auto* row = new QHBoxLayout(file_row_);
  row->setContentsMargins(0, 0, 0, 0);
  row->addWidget(file_, 1);
  row->addWidget(browse_);
  form_->addRow(tr("Ephemeris file"), file_row_);

  connect(kind_, &QComboBox::currentIndexChanged, this, [this] { commitKind(); });
  for (QLineEdit* e : {tle1_, tle2_, file_}) {
    connect(e, &QLineEdit::editingFinished, this, [this, e] { commitText(e); });
    connect(e, &QLineEdit::textEdited, this, [this, e](const QString& text) {
      markField(e, problemsAt(validateMission(withText(e, text), "mission"), e->objectName()));
    });
  }
  connect(browse_, &QPushButton::clicked, this, [this] { browse(); });
  connect(doc_, &MissionDocument::missionChanged, this, &OrbitSourceForm::refresh);
  refresh();
}

QLineEdit* OrbitSourceForm::textField(const QString& path) const {
  for (QLineEdit* e : {tle1_, tle2_, file_})
    if (e->objectName() == path) return e;
  return nullptr;
}

void OrbitSourceForm::refresh() {
  const OrbitSpec& o = doc_->mission().orbit;
  filling_ = true;
  kind_->setCurrentIndex(kind_->findData(static_cast<int>(o.kind)));
  tle1_->setText(QString::fromStdString(o.tle_line1));
  tle2_->setText(QString::fromStdString(o.tle_line2));
  file_->setText(QString::fromStdString(o.ephemeris_file));
  filling_ = false;
  form_->setRowVisible(tle1_, o.kind == OrbitKind::Tle);
  form_->setRowVisible(tle2_, o.kind == OrbitKind::Tle);
  form_->setRowVisible(file_row_, o.kind == OrbitKind::Ephemeris);
  const std::vector<std::string> msgs = validateMission(doc_->mission(), "mission");
  for (QLineEdit* e : {tle1_, tle2_, file_}) markField(e, problemsAt(msgs, e->objectName()));
  emit analyticChanged(analytic(o.kind));
}

Mission OrbitSourceForm::withText(const QLineEdit* edit, const QString& text) const {
  Mission m = doc_->mission();
  const std::string s = text.toStdString();
  if (edit == tle1_) m.orbit.tle_line1 = s;
  if (edit == tle2_) m.orbit.tle_line2 = s;
  if (edit == file_) m.orbit.ephemeris_file = s;
  return m;
}

void OrbitSourceForm::commitKind() {
  if (filling_) return;
  Mission m = doc_->mission();
  const auto k = static_cast<OrbitKind>(kind_->currentData().toInt());
  if (k == m.orbit.kind) return;
  m.orbit.kind = k;
  if (analytic(k) && !analytic(doc_->mission().orbit.kind)) m.orbit.j2 = true;  // the default
  if (!analytic(k)) m.orbit.j2 = false;
  doc_->undoStack()->push(new ReplaceMissionCommand(doc_, m, tr("Orbit kind %1").arg(kind_->currentText())));
}

void OrbitSourceForm::commitText(QLineEdit* edit) {
  if (filling_) return;
  const Mission m = withText(edit, edit->text());
  const OrbitSpec& a = m.orbit;
  const OrbitSpec& b = doc_->mission().orbit;
  if (a.tle_line1 == b.tle_line1 && a.tle_line2 == b.tle_line2 && a.ephemeris_file == b.ephemeris_file) return;
  doc_->undoStack()->push(new ReplaceMissionCommand(doc_, m, tr("Edit %1").arg(edit->objectName())));
}

void OrbitSourceForm::browse() {
  const QString folder = doc_->path().isEmpty() ? QDir::currentPath() : QFileInfo(doc_->path()).absolutePath();
  const QString chosen = QFileDialog::getOpenFileName(this, tr("Ephemeris file"), folder, fileFilters());
  if (chosen.isEmpty()) return;
  Mission m = doc_->mission();
  // Relative to the mission file's folder when it has one (what the scenario's "file" means).
  m.orbit.base_dir = doc_->path().isEmpty() ? std::string() : folder.toStdString();
  m.orbit.ephemeris_file =
      (doc_->path().isEmpty() ? chosen : QDir(folder).relativeFilePath(chosen)).toStdString();
  doc_->undoStack()->push(new ReplaceMissionCommand(doc_, m, tr("Ephemeris file %1").arg(chosen)));
}

}  // namespace vizir::ui
