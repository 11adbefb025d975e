#include "ui/util/field_problems.hpp"

#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QValidator>
#include <QVariant>

namespace vizir::ui {
namespace {
const char* const kMarked = "vizirFieldProblems";
const char* const kOwnTip = "vizirOwnToolTip";
}  // namespace

QStringList problemsAt(const std::vector<std::string>& messages, const QString& path) {
  // validateMission's lines read "label: /pointer: message".
  QStringList out;
  for (const std::string& m : messages) {
    const QString q = QString::fromStdString(m);
    if (q.contains(QStringLiteral(": ") + path + QChar(':')) ||
        q.contains(QStringLiteral(": ") + path + QChar('/')))
      out << q;
  }
  return out;
}

void markField(QWidget* field, const QStringList& problems) {
  const bool was = isMarked(field);
  if (!was) field->setProperty(kOwnTip, field->toolTip());
  if (problems.isEmpty()) {
    if (!was) return;
    field->setStyleSheet(QString());
    field->setToolTip(field->property(kOwnTip).toString());
    field->setProperty(kMarked, false);
    return;
  }
  field->setProperty(kMarked, true);
  field->setStyleSheet(QStringLiteral("%1 { border: 2px solid #d00000; border-radius: 3px; }")
                           .arg(QString::fromLatin1(field->metaObject()->className())));
  field->setToolTip(problems.join(QChar('\n')));
}

bool isMarked(const QWidget* field) { return field->property(kMarked).toBool(); }

void checkWhileTyping(QDoubleSpinBox* box, std::function<QStringList(double)> check) {
  // The spin box's own textChanged waits for Enter (keyboard tracking is off): its line edit's
  // does not (but it is silent when the value is set: the spin box's signal says that).
  auto recheck = [box, check = std::move(check)] {
    QString text = box->text();
    int pos = 0;
    if (box->validate(text, pos) != QValidator::Acceptable) return;
    markField(box, check(box->valueFromText(box->cleanText())));
  };
  QObject::connect(box, &QDoubleSpinBox::textChanged, box, recheck);
  if (auto* edit = box->findChild<QLineEdit*>()) QObject::connect(edit, &QLineEdit::textChanged, box, recheck);
}

}  // namespace vizir::ui
