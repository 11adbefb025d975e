// Editable forms for the mission's orbit (its kind; the numbers of the analytic kinds, or a TLE's
// lines or an ephemeris file: orbit_source_form.hpp), spacecraft, camera with its detector arrays, and
// controller, units on every field. Each change is one undoable command (ReplaceMissionCommand
// named after the field); the validator's messages for each section (the same text as
// `vizir-cli check`) are shown under it. Values outside the rules are accepted and flagged, so
// the user sees why: at the field itself as it is typed (red frame, the message as its tip).
#pragma once

#include <QWidget>
#include <functional>
#include <vector>

#include "core/mission/mission.hpp"

class QDoubleSpinBox;
class QLabel;
class QTableWidget;

namespace vizir::ui {

class MissionDocument;
class OrbitSourceForm;

class MissionFormPanel : public QWidget {
  Q_OBJECT

 public:
  explicit MissionFormPanel(MissionDocument* doc, QWidget* parent = nullptr);

  /// The spin box of a field by its scenario path ("/orbit/altitude_km"), or nullptr.
  QDoubleSpinBox* field(const QString& path) const;
  QTableWidget* arraysTable() const { return arrays_; }
  /// The problems label of a section ("/orbit", "/spacecraft", "/camera", "/controller").
  QLabel* problems(const QString& section) const;
  /// The orbit's kind, TLE lines and ephemeris file (orbit_source_form.hpp).
  OrbitSourceForm* orbitSource() const { return orbit_source_; }

 private:
  struct Field {
    QString path;
    std::function<double(const Mission&)> get;
    std::function<void(Mission&, double)> set;
    QDoubleSpinBox* box = nullptr;
  };
  void refresh();
  void commit(const Field& f);
  void commitArrays();

  MissionDocument* doc_;
  std::vector<Field> fields_;
  std::vector<std::pair<QString, QLabel*>> problems_;
  QTableWidget* arrays_ = nullptr;
  OrbitSourceForm* orbit_source_ = nullptr;
  bool filling_ = false;
};

}  // namespace vizir::ui
