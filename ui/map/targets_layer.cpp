#include "ui/map/targets_layer.hpp"

#include <QPainterPath>

#include "ui/map/map_wrap.hpp"

namespace vizir::ui {
namespace {

constexpr double kPointRadius_px = 6.0;
constexpr double kSmallArea_px = 8.0;

/// The name in the verdict's colour over a dark halo, so it reads on the day image.
void drawName(QPainter& p, const QPointF& at, const QString& name, const QColor& c) {
  QPainterPath path;
  path.addText(at, p.font(), name);
  p.setPen(QPen(QColor(0, 0, 0, 200), 3));
  p.setBrush(Qt::NoBrush);
  p.drawPath(path);
  p.setPen(Qt::NoPen);
  p.setBrush(c);
  p.drawPath(path);
}

}  // namespace

void drawTargets(QPainter& p, const MapView& v, const std::vector<TargetSpec>& targets,
                 const std::vector<TargetStatus>& status) {
  p.save();
  QFont f = p.font();
  f.setPointSizeF(8.5);
  f.setBold(true);
  p.setFont(f);
  for (size_t k = 0; k < targets.size(); ++k) {
    const TargetSpec& t = targets[k];
    const QColor c = verdictColour(k < status.size() ? status[k].verdict : TargetVerdict::NotComputed);
    const QString name = QString::fromStdString(t.name);
    const bool area = t.kind == TargetKind::Area;
    const Unwrapped u = area ? unwrapGeo(v, t.polygon_deg) : unwrapGeo(v, std::vector<LatLonDeg>{t.point_deg});
    forEachCopy(p, v, u.lon_min, u.lon_max, [&] {
      const QPointF at = u.poly.first();
      const QRectF box = u.poly.boundingRect();
      if (area) {
        QColor fill = c;
        fill.setAlpha(90);
        p.setPen(QPen(c, 2));
        p.setBrush(fill);
        p.drawPolygon(u.poly);
      }
      if (!area || std::max(box.width(), box.height()) < kSmallArea_px) {
        p.setPen(QPen(Qt::black, 1.5));
        p.setBrush(c);
        if (area) {
          const double r = kPointRadius_px;
          p.drawPolygon(QPolygonF({at + QPointF(0, -r), at + QPointF(r, 0), at + QPointF(0, r), at + QPointF(-r, 0)}));
        } else {
          p.drawEllipse(at, kPointRadius_px, kPointRadius_px);
        }
      }
      // Below right, clear of a route's label (above right of its first point).
      drawName(p, QPointF(box.right() + kPointRadius_px + 2, box.bottom() + 10), name, c);
    });
  }
  p.restore();
}

}  // namespace vizir::ui
