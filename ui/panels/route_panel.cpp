#include "ui/panels/route_panel.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QRegularExpression>
#include <QVBoxLayout>
#include <tuple>

#include "core/mission/mission_json.hpp"
#include "core/mission/mission_names.hpp"
#include "ui/document/commands/edit_route_command.hpp"
#include "ui/document/mission_document.hpp"
#include "ui/document/route_points.hpp"
#include "ui/util/field_problems.hpp"

namespace vizir::ui {
namespace {

QDoubleSpinBox* spin(QWidget* parent, double lo, double hi, int decimals, const QString& suffix) {
  auto* s = new QDoubleSpinBox(parent);
  s->setRange(lo, hi);
  s->setDecimals(decimals);
  s->setSuffix(suffix);
  s->setKeyboardTracking(false);
  return s;
}

constexpr LawKind kAllLaws[] = {LawKind::ZeroPitch, LawKind::Alignment, LawKind::Optimal,
                                LawKind::RouteFollowing};

}  // namespace

RoutePanel::RoutePanel(MissionDocument* doc, QWidget* parent)
    : QWidget(parent), doc_(doc), title_(new QLabel(this)), form_(new QWidget(this)) {
  setObjectName(QStringLiteral("routePanel"));
  name_ = new QLineEdit(form_);
  start_ = spin(form_, 0, 1e7, 3, tr(" s"));
  start_->setObjectName(QStringLiteral("routeStart"));
  hasDuration_ = new QCheckBox(tr("fixed"), form_);
  duration_ = spin(form_, 0.001, 1e6, 3, tr(" s"));
  law_ = new QComboBox(form_);
  law_->setObjectName(QStringLiteral("routeLaw"));
  array_ = new QComboBox(form_);
  roll_ = spin(form_, -180, 180, 4, tr(" deg"));
  pitch_ = spin(form_, -180, 180, 4, tr(" deg"));
  auto* durRow = new QHBoxLayout;
  durRow->addWidget(hasDuration_);
  durRow->addWidget(duration_, 1);
  auto* form = new QFormLayout(form_);
  form->addRow(tr("Name"), name_);
  form->addRow(tr("Start"), start_);
  form->addRow(tr("Duration"), durRow);
  form->addRow(tr("Law"), law_);
  form->addRow(tr("Reference array"), array_);
  form->addRow(tr("Start roll"), roll_);
  form->addRow(tr("Start pitch"), pitch_);
  problems_ = new QLabel(this);
  problems_->setObjectName(QStringLiteral("routeProblems"));
  problems_->setWordWrap(true);
  problems_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  problems_->setStyleSheet(QStringLiteral("color: #c00000"));
  auto* col = new QVBoxLayout(this);
  col->addWidget(title_);
  col->addWidget(form_);
  col->addWidget(problems_);
  col->addStretch(1);

  connect(name_, &QLineEdit::editingFinished, this, &RoutePanel::commit);
  for (QDoubleSpinBox* s : {start_, duration_, roll_, pitch_})
    connect(s, &QDoubleSpinBox::valueChanged, this, &RoutePanel::commit);
  connect(hasDuration_, &QCheckBox::toggled, this, &RoutePanel::commit);
  connect(law_, &QComboBox::currentIndexChanged, this, &RoutePanel::commit);
  connect(array_, &QComboBox::currentIndexChanged, this, &RoutePanel::commit);
  connect(doc_, &MissionDocument::missionChanged, this, &RoutePanel::refresh);
  // Flagged at the field while it is typed: the validator's messages for the value as typed.
  using Set = void (*)(RouteSpec&, double);
  const std::tuple<QDoubleSpinBox*, const char*, Set> checked[] = {
      {start_, "start_s", [](RouteSpec& r, double v) { r.start_s = v; }},
      {duration_, "duration_s", [](RouteSpec& r, double v) { r.duration_s = v; }},
      {roll_, "start_roll_deg", [](RouteSpec& r, double v) { r.start_roll_deg = v; }},
      {pitch_, "start_pitch_deg", [](RouteSpec& r, double v) { r.start_pitch_deg = v; }}};
  for (const auto& [box, key, set] : checked)
    checkWhileTyping(box, [this, key = QString::fromLatin1(key), set = set](double v) {
      if (route_ < 0 || route_ >= static_cast<int>(doc_->mission().routes.size())) return QStringList();
      Mission m = doc_->mission();
      set(m.routes[route_], v);
      const std::vector<std::string> msgs = validateMission(m, "mission");
      QStringList lines = problemsAt(msgs, QStringLiteral("/routes/%1/%2").arg(route_).arg(key));
      // An order or overlap message sits at the other route's start and names this one.
      const QRegularExpression names(QStringLiteral("(/routes/%1\\b)|(\\broute %1\\b)").arg(route_));
      if (key == QLatin1String("start_s"))
        for (const QString& l : problemsAt(msgs, QStringLiteral("/routes")))
          if (l.contains(QLatin1String("/start_s: ")) && !lines.contains(l) &&
              names.match(l.section(QLatin1String("/start_s: "), 1)).hasMatch())
            lines << l;
      return lines;
    });
  refresh();
}

void RoutePanel::setRoute(int route) {
  route_ = route;
  refresh();
}

void RoutePanel::setResult(const ComputeResultPtr& r) {
  result_ = r;
  refresh();
}

void RoutePanel::refresh() {
  const Mission& m = doc_->mission();
  if (route_ >= static_cast<int>(m.routes.size())) route_ = -1;
  form_->setEnabled(route_ >= 0);
  if (route_ < 0) {
    title_->setText(tr("No route selected: click one on the map, or pick a kind in the Routes "
                       "tool bar and click the map to draw one."));
    title_->setWordWrap(true);
    problems_->clear();
    return;
  }
  const RouteSpec& r = m.routes[route_];
  filling_ = true;
  title_->setText(tr("<b>%1</b> (route %2): %3, %4 points")
                      .arg(r.name.empty() ? tr("Route %1").arg(route_) : QString::fromStdString(r.name).toHtmlEscaped())
                      .arg(route_)
                      .arg(QString::fromLatin1(toString(r.kind)))
                      .arg(routePoints(r).size()));
  name_->setText(QString::fromStdString(r.name));
  start_->setValue(r.start_s);
  hasDuration_->setChecked(r.duration_s.has_value());
  duration_->setEnabled(r.duration_s.has_value());
  duration_->setValue(r.duration_s.value_or(60.0));
  law_->clear();
  for (LawKind l : kAllLaws)
    if (lawAllowed(r.kind, l)) law_->addItem(QString::fromLatin1(toString(l)), static_cast<int>(l));
  law_->setCurrentIndex(law_->findData(static_cast<int>(r.law)));
  array_->clear();
  for (size_t a = 0; a < m.camera.arrays.size(); ++a)
    array_->addItem(QStringLiteral("%1 %2").arg(a).arg(QString::fromStdString(m.camera.arrays[a].name)));
  array_->setCurrentIndex(r.reference_array);
  const bool track = r.kind == RouteKind::Track;
  roll_->setEnabled(track);
  pitch_->setEnabled(track);
  roll_->setValue(r.start_roll_deg);
  pitch_->setValue(r.start_pitch_deg);
  filling_ = false;

  // The validator's messages about this route (at its path, or naming it, as an order or
  // overlap message does), then the last computation's verdict.
  QStringList lines;
  const QRegularExpression about(QStringLiteral("(/routes/%1([/: ]|$))|(\\broute %1\\b)").arg(route_));
  for (const std::string& msg : validateMission(m, "mission")) {
    const QString q = QString::fromStdString(msg);
    if (about.match(q).hasMatch()) lines << q;
  }
  if (result_ && route_ < static_cast<int>(result_->routes.size()) &&
      result_->mission.routes.size() == m.routes.size() && !result_->routes[route_].error.empty()) {
    const QString error = QString::fromStdString(result_->routes[route_].error);
    bool said = false;  // an invalid route's error is the validator's message, already listed
    for (const QString& l : lines) said = said || l.endsWith(error);
    if (!said) lines << error;
  }
  if (result_ && route_ < static_cast<int>(result_->routes.size()) &&
      result_->mission.routes.size() == m.routes.size())
    for (const std::string& w : result_->routes[route_].warnings)
      lines << tr("Warning: %1").arg(QString::fromStdString(w));
  problems_->setText(lines.join(QChar('\n')));
}

void RoutePanel::commit() {
  if (filling_ || route_ < 0) return;
  RouteSpec r = doc_->mission().routes[route_];
  r.name = name_->text().toStdString();
  r.start_s = start_->value();
  duration_->setEnabled(hasDuration_->isChecked());
  r.duration_s = hasDuration_->isChecked() ? std::optional<double>(duration_->value()) : std::nullopt;
  if (law_->currentIndex() >= 0) r.law = static_cast<LawKind>(law_->currentData().toInt());
  if (array_->currentIndex() >= 0) r.reference_array = array_->currentIndex();
  if (r.kind == RouteKind::Track) {
    r.start_roll_deg = roll_->value();
    r.start_pitch_deg = pitch_->value();
  }
  const RouteSpec& old = doc_->mission().routes[route_];
  if (r.name == old.name && r.start_s == old.start_s && r.duration_s == old.duration_s &&
      r.law == old.law && r.reference_array == old.reference_array &&
      r.start_roll_deg == old.start_roll_deg && r.start_pitch_deg == old.start_pitch_deg)
    return;
  doc_->undoStack()->push(new EditRouteCommand(doc_, route_, r));
}

}  // namespace vizir::ui
