// The orbit's kind and, for the kinds that read their orbit from elsewhere, where from: the two
// lines of a TLE (monospace, 69 columns) or an ephemeris file (CCSDS OEM or telemetry CSV) with a
// Browse button. Part of the Edit parameters dock's Orbit section (mission_form_panel.hpp). Each
// change is one undoable command; a field is flagged as it is typed with the validator's message
// (`vizir-cli check`'s: the pointer and, for a TLE, the column).
#pragma once

#include <QWidget>

#include "core/mission/mission.hpp"

class QComboBox;
class QFormLayout;
class QLineEdit;
class QPushButton;

namespace vizir::ui {

class MissionDocument;

class OrbitSourceForm : public QWidget {
  Q_OBJECT

 public:
  explicit OrbitSourceForm(MissionDocument* doc, QWidget* parent = nullptr);

  QComboBox* kindBox() const { return kind_; }
  /// The text field of "/orbit/tle_line1", "/orbit/tle_line2" or "/orbit/file", else nullptr.
  QLineEdit* textField(const QString& path) const;
  QPushButton* browseButton() const { return browse_; }
  /// Shows the document's orbit (called when the mission changes).
  void refresh();

 signals:
  /// The kind shown changed: the analytic kinds' number fields apply or not.
  void analyticChanged(bool analytic);

 private:
  void commitKind();
  void commitText(QLineEdit* edit);
  void browse();
  /// The mission with `edit`'s text in its field.
  Mission withText(const QLineEdit* edit, const QString& text) const;

  MissionDocument* doc_;
  QFormLayout* form_ = nullptr;
  QComboBox* kind_ = nullptr;
  QLineEdit* tle1_ = nullptr;
  QLineEdit* tle2_ = nullptr;
  QLineEdit* file_ = nullptr;
  QPushButton* browse_ = nullptr;
  QWidget* file_row_ = nullptr;
  bool filling_ = false;
};

}  // namespace vizir::ui
