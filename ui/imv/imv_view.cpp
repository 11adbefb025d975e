#include "ui/imv/imv_view.hpp"

#include <QPainter>
#include <algorithm>

#include "ui/imv/imv_arrows.hpp"

namespace vizir::ui {

ImvView::ImvView(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("imvView"));
  setMinimumSize(240, 140);
}

QColor ImvView::smearColour(double px) {
  if (px <= kGood_px) return QColor(40, 170, 60);
  if (px <= kLimit_px) return QColor(235, 170, 30);
  return QColor(210, 40, 40);
}

void ImvView::setResult(const ComputeResultPtr& r) {
  result_ = r;
  recompute();
}

void ImvView::setTime(double t_s) {
  t_s_ = t_s;
  recompute();
}

void ImvView::recompute() {
  field_ = result_ ? imvFieldAt(*result_, t_s_) : ImvField{};
  update();
}

void ImvView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), palette().base());
  p.setRenderHint(QPainter::Antialiasing);
  if (field_.route < 0 || field_.arrays.empty()) {
    p.setPen(palette().text().color());
    p.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap,
               tr("No route is being imaged at t = %1 s").arg(t_s_, 0, 'f', 1));
    return;
  }
  // Focal-plane extent, mm.
  double zmin = 1e9, zmax = -1e9, xmin = 1e9, xmax = -1e9;
  for (const auto& a : field_.arrays) {
    zmin = std::min(zmin, a.z0_mm);
    zmax = std::max(zmax, a.z1_mm);
    xmin = std::min(xmin, a.x_mm);
    xmax = std::max(xmax, a.x_mm);
  }
  const double band_px = 12.0;
  const QRectF area = QRectF(rect()).adjusted(50, 72, -80, -34);  // room for the arrows above
  const double sz = area.width() / std::max(1.0, zmax - zmin);
  const double xspan = std::max(1.0, xmax - xmin);
  auto toY = [&](double x_mm) {
    return xmax == xmin ? area.center().y() : area.bottom() - (x_mm - xmin) / xspan * area.height();
  };
  p.setPen(palette().text().color());
  p.drawText(QRectF(4, 2, width() - 8, 20), Qt::AlignLeft | Qt::AlignVCenter,
             tr("Route %1, t = %2 s: smear (upper band longitudinal, lower transverse)")
                 .arg(field_.route).arg(field_.t_s, 0, 'f', 1));
  for (const auto& a : field_.arrays) {
    const double y = toY(a.x_mm);
    double worstL = 0, worstT = 0;
    for (const auto& c : a.cells) {
      const double w = (a.z1_mm - a.z0_mm) / a.cells.size() * sz;
      const double x = area.left() + (c.z_mm - zmin) * sz - w / 2;
      const QColor miss(120, 120, 120);
      p.fillRect(QRectF(x, y - band_px, w + 0.5, band_px), c.valid ? smearColour(c.smear_long_px) : miss);
      p.fillRect(QRectF(x, y, w + 0.5, band_px), c.valid ? smearColour(c.smear_trans_px) : miss);
      if (c.valid) {
        worstL = std::max(worstL, c.smear_long_px);
        worstT = std::max(worstT, c.smear_trans_px);
      }
    }
    const double x0 = area.left() + (a.z0_mm - zmin) * sz, x1 = area.left() + (a.z1_mm - zmin) * sz;
    p.setPen(QPen(palette().text().color(), 1));
    p.setBrush(Qt::NoBrush);
    p.drawRect(QRectF(x0, y - band_px, x1 - x0, 2 * band_px));
    p.drawText(QPointF(4, y + 4), a.name.isEmpty() ? QStringLiteral("array") : a.name);
    p.drawText(QPointF(x1 + 6, y - 2), tr("L %1 px").arg(worstL, 0, 'f', 3));
    p.drawText(QPointF(x1 + 6, y + 11), tr("T %1 px").arg(worstT, 0, 'f', 3));
  }
  // Residual IMV arrows (imv_arrows.hpp) from the band's centre line.
  const double arrowScale = paintImvArrows(
      p, imvArrowSamples(field_),
      [&](double x_mm, double z_mm) { return QPointF(area.left() + (z_mm - zmin) * sz, toY(x_mm)); }, kArrow_px);
  if (arrowScale > 0.0)
    p.drawText(QPointF(4, 34), tr("arrows: residual IMV, %1 px = 1 mm/s").arg(arrowScale, 0, 'g', 3));
  // Legend.
  const double ly = height() - 18;
  double lx = 50;
  for (auto [text, px] : {std::pair{tr("≤ 0.3 px"), 0.1}, {tr("0.3-0.5 px"), 0.4}, {tr("> 0.5 px"), 1.0}}) {
    p.fillRect(QRectF(lx, ly, 14, 10), smearColour(px));
    p.setPen(palette().text().color());
    p.drawText(QPointF(lx + 18, ly + 9), text);
    lx += 110;
  }
  p.drawText(QPointF(lx, ly + 9), tr("z, mm: %1 .. %2").arg(zmin, 0, 'f', 1).arg(zmax, 0, 'f', 1));
}

}  // namespace vizir::ui
