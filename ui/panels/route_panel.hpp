// The selected route's settings: name, start time, duration, law (only the laws its kind takes),
// reference array and, for a track, the start roll and pitch. Every change is an EditRouteCommand;
// the validator's messages about this route (the same text as `vizir-cli check`) and the last
// computation's error for it are shown below the form.
#pragma once

#include <QWidget>

#include "ui/worker/guidance_worker.hpp"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QFormLayout;
class QLabel;
class QLineEdit;

namespace vizir::ui {

class MissionDocument;

class RoutePanel : public QWidget {
  Q_OBJECT

 public:
  explicit RoutePanel(MissionDocument* doc, QWidget* parent = nullptr);

  int route() const { return route_; }
  QComboBox* lawBox() const { return law_; }
  QDoubleSpinBox* startBox() const { return start_; }
  QLabel* problemsLabel() const { return problems_; }

 public slots:
  void setRoute(int route);
  void setResult(const vizir::ui::ComputeResultPtr& r);

 private:
  void refresh();
  void commit();

  MissionDocument* doc_;
  int route_ = -1;
  ComputeResultPtr result_;
  bool filling_ = false;
  QLabel* title_;
  QLineEdit* name_;
  QDoubleSpinBox* start_;
  QCheckBox* hasDuration_;
  QDoubleSpinBox* duration_;
  QComboBox* law_;
  QComboBox* array_;
  QDoubleSpinBox* roll_;
  QDoubleSpinBox* pitch_;
  QLabel* problems_;
  QWidget* form_;
};

}  // namespace vizir::ui
