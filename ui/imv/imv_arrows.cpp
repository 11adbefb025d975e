#include "ui/imv/imv_arrows.hpp"

#include <QPainter>
#include <QPolygonF>
#include <algorithm>
#include <cmath>

namespace vizir::ui {

std::vector<ImvArrow> imvArrowSamples(const ImvField& field, int per_array) {
  std::vector<ImvArrow> out;
  for (const ImvArrayField& a : field.arrays) {
    const int n = static_cast<int>(a.cells.size());
    if (n == 0 || per_array < 1) continue;
    const int k = std::min(per_array, n);
    for (int i = 0; i < k; ++i) {
      const int c = k == 1 ? n / 2 : static_cast<int>(std::lround(double(i) * (n - 1) / (k - 1)));
      const ImvCell& cell = a.cells[c];
      if (cell.valid) out.push_back({cell.x_mm, cell.z_mm, cell.dvx_mm_s, cell.vz_mm_s});
    }
  }
  return out;
}

QPointF imvArrowOffset(const ImvArrow& a, double px_per_mm_s) {
  return QPointF(a.vz_mm_s, -a.dvx_mm_s) * px_per_mm_s;
}

double paintImvArrows(QPainter& p, const std::vector<ImvArrow>& arrows,
                      const std::function<QPointF(double, double)>& toScreen, double longest_px) {
  double longest = 0.0;
  for (const ImvArrow& a : arrows) longest = std::max(longest, std::hypot(a.dvx_mm_s, a.vz_mm_s));
  if (!(longest > 0.0)) return 0.0;
  const double scale = longest_px / longest;
  p.save();
  p.setPen(QPen(QColor(20, 20, 20), 1.4));
  p.setBrush(QColor(20, 20, 20));
  for (const ImvArrow& a : arrows) {
    const QPointF tail = toScreen(a.x_mm, a.z_mm);
    const QPointF d = imvArrowOffset(a, scale);
    const double len = std::hypot(d.x(), d.y());
    if (len < 1.0) continue;  // below a pixel: nothing to show
    const QPointF head = tail + d;
    p.drawLine(tail, head);
    const QPointF u = d / len, nrm(-u.y(), u.x());
    const double h = std::min(6.0, 0.5 * len);
    p.drawPolygon(QPolygonF({head, head - u * h + nrm * (0.5 * h), head - u * h - nrm * (0.5 * h)}));
  }
  p.restore();
  return scale;
}

}  // namespace vizir::ui
