// An input field flagged where the problem is, as the user types: a red frame and the
// validator's messages (the text of `vizir-cli check`) as the field's tool tip; the field's own
// tip comes back once the value is right again.
#pragma once

#include <QString>
#include <QStringList>
#include <functional>
#include <string>
#include <vector>

class QDoubleSpinBox;
class QWidget;

namespace vizir::ui {

/// The messages of validateMission() about the JSON pointer `path` or anything under it.
QStringList problemsAt(const std::vector<std::string>& messages, const QString& path);
/// Frames `field` red with `problems` as its tool tip, or clears both (no problems).
void markField(QWidget* field, const QStringList& problems);
/// Whether markField flagged the field.
bool isMarked(const QWidget* field);
/// Re-checks `box` at every keystroke (before Enter commits it): `check` gets the value the
/// text stands for and returns the problems of that value; the field is marked with them.
/// Text that is not a number yet ("", "-") changes nothing.
void checkWhileTyping(QDoubleSpinBox* box, std::function<QStringList(double)> check);

}  // namespace vizir::ui
