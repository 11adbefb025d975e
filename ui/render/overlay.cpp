#include "ui/render/overlay.hpp"

#include <QFont>
#include <QLinearGradient>
#include <QPainter>

namespace vizir::render {

void paintOverlay(QImage& frame, const SceneState& s) {
  QPainter p(&frame);
  p.setRenderHint(QPainter::Antialiasing);
  QFont font(QStringLiteral("DejaVu Sans"));
  // A fortieth of the height, narrower in a narrow frame (a side-by-side pane), 8 px at least.
  font.setPixelSize(std::max(8, std::min(frame.height() / 40, frame.width() / 56)));
  p.setFont(font);
  const int line = p.fontMetrics().height();
  int y = line;
  for (const std::string& text : s.overlay) {
    p.setPen(QColor(0, 0, 0, 200));
    p.drawText(QPoint(9, y + 1), QString::fromStdString(text));
    p.setPen(QColor(235, 235, 235));
    p.drawText(QPoint(8, y), QString::fromStdString(text));
    y += line;
  }
  if (s.swath.smear_px.empty()) return;
  // Legend of the swath colours: smear in pixels over the accumulation time.
  const QString label = QStringLiteral("swath smear 0 .. %1 px").arg(s.smear_scale_px);
  const int w = std::max(60, frame.width() / 5), h = std::max(6, line / 2);
  const int right = std::max(w, p.fontMetrics().horizontalAdvance(label));  // the label fits too
  const QRect bar(frame.width() - right - 12, frame.height() - h - line - 10, w, h);
  QLinearGradient g(bar.topLeft(), bar.topRight());
  for (double u : {0.0, 0.5, 1.0}) {
    const Rgb c = smearColour(u * s.smear_scale_px, s.smear_scale_px);
    g.setColorAt(u, QColor::fromRgbF(c.r, c.g, c.b));
  }
  p.fillRect(bar, g);
  p.setPen(QColor(235, 235, 235));
  p.drawText(QPoint(bar.left(), bar.bottom() + line), label);
}

}  // namespace vizir::render
