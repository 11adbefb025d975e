// Each target's windows on a timeline, in the Targets list's "Windows" column: the row's
// windows as bands over the computed span, coloured by their verdicts (target_verdicts.hpp),
// the route a Plan chose there as a white bar under its band, and the window's current time as
// a red line. Paints what it is given; bandAt() tells the dock which band a click is on.
#pragma once

#include <QColor>
#include <QStyledItemDelegate>
#include <vector>

namespace vizir::ui {

struct WindowBand {
  double t0_s = 0.0, t1_s = 0.0;
  QColor colour;
  int window = -1;                     ///< the opportunity's index in the run
  double route_t0_s = 0.0, route_t1_s = 0.0;  ///< the planned route (t1 > t0) or none
};

class WindowBandsDelegate : public QStyledItemDelegate {
 public:
  using QStyledItemDelegate::QStyledItemDelegate;

  /// One list of bands per row, over [t0, t1].
  void setBands(std::vector<std::vector<WindowBand>> rows, double t0_s, double t1_s);
  void setTime(double t_s) { t_s_ = t_s; }
  /// The band of `row` nearest to the time under x in `cell` (nullptr: none).
  const WindowBand* bandAt(int row, const QRect& cell, int x) const;

  void paint(QPainter* p, const QStyleOptionViewItem& option, const QModelIndex& index) const override;
  QSize sizeHint(const QStyleOptionViewItem& option, const QModelIndex& index) const override;

 private:
  double xOf(const QRect& r, double t_s) const;

  std::vector<std::vector<WindowBand>> rows_;
  double t0_s_ = 0.0, t1_s_ = 1.0, t_s_ = 0.0;
};

}  // namespace vizir::ui
