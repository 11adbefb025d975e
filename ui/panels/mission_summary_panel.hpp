// Read-only overview of the loaded mission: every section of the scenario file as a tree of
// "property | value unit" rows, routes last with kind, law, start and duration on one line.
// Rebuilt from MissionDocument::mission() on every missionChanged.
#pragma once

#include <QWidget>

#include "core/mission/mission.hpp"

class QLabel;
class QTreeWidget;
class QTreeWidgetItem;

namespace vizir::ui {

class MissionDocument;

class MissionSummaryPanel : public QWidget {
  Q_OBJECT

 public:
  explicit MissionSummaryPanel(MissionDocument* doc, QWidget* parent = nullptr);

  QTreeWidget* tree() const { return tree_; }
  /// One line per route as shown in the Routes section: "track · alignment · 535 s → 615 s".
  static QString routeSummary(const RouteSpec& r);

 public slots:
  void refresh();

 private:
  void fill(const Mission& m);

  MissionDocument* doc_;
  QLabel* title_;
  QTreeWidget* tree_;
};

}  // namespace vizir::ui
