// Overview of the loaded mission (read-only but for the routes' names, edited in the table): a
// title, the routes table and, below it, the tree of every other parameter with units.
// Rebuilt from MissionDocument::mission() on missionChanged.
#pragma once

#include <QWidget>

#include "ui/worker/guidance_worker.hpp"

class QLabel;
class QSplitter;

namespace vizir::ui {

class MissionDocument;
class MissionParametersTree;
class RouteTable;

class MissionSummaryPanel : public QWidget {
  Q_OBJECT

 public:
  explicit MissionSummaryPanel(MissionDocument* doc, QWidget* parent = nullptr);

  RouteTable* routeTable() const { return routes_; }
  MissionParametersTree* parametersTree() const { return params_; }

 public slots:
  void refresh();
  /// The last computation: its routes' verdicts are marked in the table.
  void setResult(const vizir::ui::ComputeResultPtr& r);

 protected:
  void resizeEvent(QResizeEvent* e) override;

 private:
  void fitRoutes();

  bool userSized_ = false;
  MissionDocument* doc_;
  QLabel* title_;
  QLabel* subtitle_;
  QLabel* routesLabel_;
  RouteTable* routes_;
  MissionParametersTree* params_;
  QSplitter* splitter_;
  ComputeResultPtr result_;
};

}  // namespace vizir::ui
