#include "ui/targets/window_bands_delegate.hpp"

#include <QApplication>
#include <QPainter>
#include <algorithm>
#include <cmath>

namespace vizir::ui {
namespace {

constexpr int kMargin_px = 3;
constexpr double kMinBand_px = 3.0;  // a 50 s window in a day is < 1 px: still seen

}  // namespace

void WindowBandsDelegate::setBands(std::vector<std::vector<WindowBand>> rows, double t0_s, double t1_s) {
  rows_ = std::move(rows);
  t0_s_ = t0_s;
  t1_s_ = std::max(t1_s, t0_s + 1.0);
}

double WindowBandsDelegate::xOf(const QRect& r, double t_s) const {
  const QRect in = r.adjusted(kMargin_px, 0, -kMargin_px, 0);
  return in.left() + in.width() * (t_s - t0_s_) / (t1_s_ - t0_s_);
}

const WindowBand* WindowBandsDelegate::bandAt(int row, const QRect& cell, int x) const {
  if (row < 0 || row >= static_cast<int>(rows_.size())) return nullptr;
  const WindowBand* best = nullptr;
  double best_px = 1e9;
  for (const WindowBand& b : rows_[row]) {
    const double a = xOf(cell, b.t0_s), e = std::max(xOf(cell, b.t1_s), a + kMinBand_px);
    const double d = x < a ? a - x : (x > e ? x - e : 0.0);
    if (d < best_px) {
      best_px = d;
      best = &b;
    }
  }
  return best_px <= 6.0 ? best : nullptr;
}

void WindowBandsDelegate::paint(QPainter* p, const QStyleOptionViewItem& option, const QModelIndex& index) const {
  QStyleOptionViewItem opt = option;
  initStyleOption(&opt, index);
  opt.text.clear();
  const QWidget* w = option.widget;
  (w ? w->style() : QApplication::style())->drawControl(QStyle::CE_ItemViewItem, &opt, p, w);  // background, selection
  const QRect r = option.rect;
  p->save();
  p->setRenderHint(QPainter::Antialiasing, false);
  const int mid = r.center().y();
  p->setPen(QPen(option.palette.mid().color(), 1));
  p->drawLine(QPointF(xOf(r, t0_s_), mid), QPointF(xOf(r, t1_s_), mid));
  if (index.row() < static_cast<int>(rows_.size()))
    for (const WindowBand& b : rows_[index.row()]) {
      const double a = xOf(r, b.t0_s), e = std::max(xOf(r, b.t1_s), a + kMinBand_px);
      p->fillRect(QRectF(a, r.top() + kMargin_px, e - a, r.height() - 2 * kMargin_px - 3), b.colour);
      if (b.route_t1_s > b.route_t0_s) {
        const double ra = xOf(r, b.route_t0_s), re = std::max(xOf(r, b.route_t1_s), ra + 2.0);
        p->fillRect(QRectF(ra, r.bottom() - kMargin_px - 2, re - ra, 3), Qt::white);
        p->setPen(QPen(Qt::black, 1));
        p->drawRect(QRectF(ra, r.bottom() - kMargin_px - 2, re - ra, 3));
      }
    }
  if (t_s_ >= t0_s_ && t_s_ <= t1_s_) {
    p->setPen(QPen(QColor(230, 40, 40), 2));
    p->drawLine(QPointF(xOf(r, t_s_), r.top() + 1), QPointF(xOf(r, t_s_), r.bottom() - 1));
  }
  p->restore();
}

QSize WindowBandsDelegate::sizeHint(const QStyleOptionViewItem& option, const QModelIndex& index) const {
  return QStyledItemDelegate::sizeHint(option, index).expandedTo(QSize(150, 0));
}

}  // namespace vizir::ui
