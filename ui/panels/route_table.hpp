// The mission's routes, one row each: index and name, kind, law, start, duration, end, and the
// geometry in a few words (pointing for a track, points for a path). Selecting a row selects
// the route on the map; the name is edited in place (double-click or F2 on a row: renamed()).
#pragma once

#include <QTreeWidget>

#include "core/mission/mission.hpp"
#include "ui/worker/mission_computation.hpp"

namespace vizir::ui {

class RouteTable : public QTreeWidget {
  Q_OBJECT

 public:
  enum Column { kIndex, kName, kKind, kLaw, kStart, kDuration, kGeometry, kColumnCount };

  explicit RouteTable(QWidget* parent = nullptr);
  void fill(const std::vector<RouteSpec>& routes);
  /// Marks the rows from a computation of these routes (ignored when it is of another route
  /// list): a route without an answer in red with its message as the tool tip, one with a
  /// warning in orange with the warning; the others as fill() left them.
  void markVerdicts(const ComputeResult* result);
  /// Height that shows the header, `rows` rows and the horizontal scroll bar.
  int heightForRows(int rows) const;

  /// "track · alignment · start 535 s · duration 80 s" (also the rows' tool tip).
  static QString routeSummary(const RouteSpec& r);
  static QString geometrySummary(const RouteSpec& r);

 signals:
  /// The user typed a new name for route `route` in its row.
  void renamed(int route, const QString& name);

 private:
  bool filling_ = false;
};

}  // namespace vizir::ui
