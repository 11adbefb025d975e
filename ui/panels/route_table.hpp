// The mission's routes, one row each: index and name, kind, law, start, duration, end, and the
// geometry in a few words (pointing for a track, points for a path). Read-only for now; it is
// meant to become the route list that selects routes on the map and in the plots.
#pragma once

#include <QTreeWidget>

#include "core/mission/mission.hpp"

namespace vizir::ui {

class RouteTable : public QTreeWidget {
  Q_OBJECT

 public:
  enum Column { kIndex, kName, kKind, kLaw, kStart, kDuration, kGeometry, kColumnCount };

  explicit RouteTable(QWidget* parent = nullptr);
  void fill(const std::vector<RouteSpec>& routes);
  /// Height that shows the header and `rows` rows without scrolling.
  int heightForRows(int rows) const;

  /// "track · alignment · start 535 s · duration 80 s" (also the rows' tool tip).
  static QString routeSummary(const RouteSpec& r);
  static QString geometrySummary(const RouteSpec& r);
};

}  // namespace vizir::ui
