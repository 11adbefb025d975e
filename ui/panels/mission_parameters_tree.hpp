// Every section of the scenario file but the routes, as "property | value unit" rows grouped
// under General, Orbit, Camera, Spacecraft, Controller, Disturbances, Simulation. Read-only.
#pragma once

#include <QTreeWidget>

#include "core/mission/mission.hpp"

namespace vizir::ui {

class MissionParametersTree : public QTreeWidget {
  Q_OBJECT

 public:
  explicit MissionParametersTree(QWidget* parent = nullptr);
  void fill(const Mission& m);
};

}  // namespace vizir::ui
