#include "ui/imv/imv_map_canvas.hpp"

#include <QMouseEvent>
#include <QPainter>
#include <QToolTip>
#include <algorithm>
#include <cmath>

namespace vizir::ui {

const QColor ImvMapCanvas::kInvalid(95, 95, 95);
const QColor ImvMapCanvas::kMarker(255, 255, 255);

namespace {

constexpr double kLeft = 46, kTop = 24, kRight = 78, kBottom = 34;

}  // namespace

ImvMapCanvas::ImvMapCanvas(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("imvMapCanvas"));
  setMouseTracking(true);
  setMinimumSize(260, 220);
}

void ImvMapCanvas::setGrid(std::shared_ptr<const ImvMapGrid> grid) {
  grid_ = std::move(grid);
  refresh();
}

void ImvMapCanvas::setQuantity(ImvMapQuantity q) {
  quantity_ = q;
  refresh();
}

void ImvMapCanvas::setMarker(std::optional<std::pair<double, double>> m) {
  marker_ = m;
  update();
}

void ImvMapCanvas::setMessage(const QString& text) {
  message_ = text;
  update();
}

void ImvMapCanvas::refresh() {
  values_.clear();
  valid_.clear();
  levels_.clear();
  contours_.clear();
  if (grid_ && !grid_->empty()) {
    values_ = grid_->values(quantity_);
    valid_ = grid_->valid();
    range_ = clippedRange(values_, kClipQuantile);
    flat_ = quantity_ != ImvMapQuantity::Yaw && std::abs(range_.hi) < kFlat_mm_s;
    if (flat_) range_ = {0.0, 1.0};
    levels_ = flat_ ? std::vector<double>{} : niceLevels(range_.lo, range_.hi, 6);
    for (double l : levels_) contours_.push_back(marchingSquares(values_, grid_->n, grid_->n, l, valid_));
  }
  update();
}

QRectF ImvMapCanvas::plotRect() const {
  const QRectF r = QRectF(rect()).adjusted(kLeft, kTop, -kRight, -kBottom);
  const double side = std::max(10.0, std::min(r.width(), r.height()));  // square cells
  return {r.left(), r.top(), side, side};
}

QPointF ImvMapCanvas::toPixel(double pitch_deg, double roll_deg) const {
  const QRectF pr = plotRect();
  if (!grid_ || grid_->empty()) return pr.center();
  const double c = pr.width() / grid_->n;
  return {pr.left() + (grid_->columnOf(roll_deg) + 0.5) * c, pr.bottom() - (grid_->rowOf(pitch_deg) + 0.5) * c};
}

std::optional<std::pair<int, int>> ImvMapCanvas::cellAt(const QPointF& px) const {
  if (!grid_ || grid_->empty()) return std::nullopt;
  const QRectF pr = plotRect();
  const double c = pr.width() / grid_->n;
  const int j = static_cast<int>(std::floor((px.x() - pr.left()) / c));
  const int i = static_cast<int>(std::floor((pr.bottom() - px.y()) / c));
  if (i < 0 || j < 0 || i >= grid_->n || j >= grid_->n) return std::nullopt;
  return std::pair{i, j};
}

QString ImvMapCanvas::hoverText(const QPointF& px) const {
  const auto cell = cellAt(px);
  if (!cell) return {};
  const ImvMapRow& r = grid_->at(cell->first, cell->second);
  const QString where = tr("pitch %1°, roll %2°").arg(r.pitch_deg, 0, 'f', 2).arg(r.roll_deg, 0, 'f', 2);
  if (!r.valid) return where + tr(": a sight misses the Earth");
  const double v = imvMapValue(r, quantity_);
  return where + QStringLiteral(": ") + quantityLabel(quantity_) + QStringLiteral(" ") + QString::number(v, 'g', 4);
}

QColor ImvMapCanvas::scaleColour(double f) {
  // Viridis at five stops, linear between them.
  static const QColor stops[] = {{68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};
  f = std::clamp(f, 0.0, 1.0) * 4.0;
  const int k = std::min(3, static_cast<int>(f));
  const double w = f - k;
  const QColor& a = stops[k];
  const QColor& b = stops[k + 1];
  auto mix = [w](int u, int v) { return static_cast<int>(std::lround(u + w * (v - u))); };
  return QColor(mix(a.red(), b.red()), mix(a.green(), b.green()), mix(a.blue(), b.blue()));  // 8 bits, as painted
}

QColor ImvMapCanvas::colourOf(double v) const { return scaleColour((v - range_.lo) / (range_.hi - range_.lo)); }

QString ImvMapCanvas::quantityLabel(ImvMapQuantity q) {
  switch (q) {
    case ImvMapQuantity::Longitudinal: return tr("|Vx - V*| at the edges, mm/s");
    case ImvMapQuantity::Transverse: return tr("|Vz| at the edges, mm/s");
    case ImvMapQuantity::Yaw: return tr("yaw, deg");
  }
  return {};
}

void ImvMapCanvas::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), palette().base());
  p.setPen(palette().text().color());
  if (!grid_ || grid_->empty()) {
    p.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap, message_);
    return;
  }
  const QRectF pr = plotRect();
  const int n = grid_->n;
  const double c = pr.width() / n;
  auto cellRect = [&](int i, int j) { return QRectF(pr.left() + j * c, pr.bottom() - (i + 1) * c, c, c); };
  // Heat map: one image pixel a cell, scaled without smoothing.
  QImage img(n, n, QImage::Format_RGB32);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double v = values_[static_cast<size_t>(i) * n + j];
      img.setPixelColor(j, n - 1 - i, std::isfinite(v) ? colourOf(v) : kInvalid);
    }
  p.drawImage(pr, img);
  p.setPen(Qt::NoPen);
  p.setBrush(QBrush(QColor(40, 40, 40), Qt::BDiagPattern));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (!valid_[static_cast<size_t>(i) * n + j]) p.drawRect(cellRect(i, j));
  // Iso-lines through the cell centres.
  p.setRenderHint(QPainter::Antialiasing);
  auto gridPx = [&](const GridPoint& g) { return QPointF(pr.left() + (g.x + 0.5) * c, pr.bottom() - (g.y + 0.5) * c); };
  p.setPen(QPen(QColor(0, 0, 0, 150), 1.0));
  for (const auto& level : contours_)
    for (const IsoSegment& s : level) p.drawLine(gridPx(s.a), gridPx(s.b));
  // Frame and axes: roll across, pitch up.
  p.setBrush(Qt::NoBrush);
  p.setPen(palette().text().color());
  p.drawRect(pr);
  const double G = grid_->grid_deg;
  for (double a : niceLevels(-G - 1e-9, G + 1e-9, 6)) {
    const QPointF x = toPixel(-G, a), y = toPixel(a, -G);
    p.drawLine(QPointF(x.x(), pr.bottom()), QPointF(x.x(), pr.bottom() + 4));
    p.drawText(QRectF(x.x() - 20, pr.bottom() + 4, 40, 14), Qt::AlignCenter, QString::number(a));
    p.drawLine(QPointF(pr.left() - 4, y.y()), QPointF(pr.left(), y.y()));
    p.drawText(QRectF(pr.left() - 40, y.y() - 7, 34, 14), Qt::AlignRight | Qt::AlignVCenter, QString::number(a));
  }
  p.drawText(QRectF(pr.left(), pr.bottom() + 17, pr.width(), 14), Qt::AlignCenter, tr("roll β, deg"));
  p.save();
  p.translate(10, pr.center().y());
  p.rotate(-90);
  p.drawText(QRectF(-60, -8, 120, 16), Qt::AlignCenter, tr("pitch α, deg"));
  p.restore();
  p.drawText(QRectF(4, 2, width() - 8, 20), Qt::AlignLeft | Qt::AlignVCenter,
             tr("%1 law, t = %2 s: %3")
                 .arg(grid_->law == MapLaw::Optimal ? tr("optimal") : tr("alignment"))
                 .arg(grid_->t_s, 0, 'f', 1)
                 .arg(quantityLabel(quantity_)));
  // Legend: the colour scale with the contour levels ticked, the invalid swatch below.
  const QRectF bar(pr.right() + 12, pr.top(), 14, pr.height() - 28);
  for (int k = 0; k < int(bar.height()); ++k)
    p.fillRect(QRectF(bar.left(), bar.bottom() - k - 1, bar.width(), 1), scaleColour(k / bar.height()));
  p.drawRect(bar);
  auto barY = [&](double v) { return bar.bottom() - (v - range_.lo) / (range_.hi - range_.lo) * bar.height(); };
  QFont f = p.font();
  f.setPointSizeF(7.5);
  p.setFont(f);
  for (double l : levels_) {
    p.drawLine(QPointF(bar.right(), barY(l)), QPointF(bar.right() + 4, barY(l)));
    p.drawText(QPointF(bar.right() + 6, barY(l) + 3), QString::number(l, 'g', 4));
  }
  if (flat_) {
    p.drawText(QPointF(bar.left() - 2, bar.bottom() + 10), tr("0 (< %1)").arg(kFlat_mm_s, 0, 'g', 1));
  } else {
    p.drawText(QPointF(bar.left() - 2, bar.top() - 3), QStringLiteral("≥ %1").arg(range_.hi, 0, 'g', 3));
    p.drawText(QPointF(bar.left() - 2, bar.bottom() + 10), QStringLiteral("≤ %1").arg(range_.lo, 0, 'g', 3));
  }
  const QRectF miss(bar.left(), pr.bottom() - 12, 14, 12);
  p.fillRect(miss, kInvalid);
  p.fillRect(miss, QBrush(QColor(40, 40, 40), Qt::BDiagPattern));
  p.drawText(QPointF(miss.right() + 4, miss.bottom() - 2), tr("miss"));
  // The current attitude.
  if (marker_) {
    const QPointF m = toPixel(marker_->first, marker_->second);
    if (pr.contains(m)) {
      p.setRenderHint(QPainter::Antialiasing, false);
      for (const auto& [pen, r] : {std::pair{QPen(Qt::black, 5), 9.0}, std::pair{QPen(kMarker, 2), 8.0}}) {
        p.setPen(pen);
        p.drawLine(m - QPointF(r, 0), m + QPointF(r, 0));
        p.drawLine(m - QPointF(0, r), m + QPointF(0, r));
      }
    }
  }
}

void ImvMapCanvas::mouseMoveEvent(QMouseEvent* e) {
  const QString text = hoverText(e->position());
  if (text.isEmpty())
    QToolTip::hideText();
  else
    QToolTip::showText(e->globalPosition().toPoint(), text, this);
}

}  // namespace vizir::ui
