// Paints an ImvMapGrid: the heat map of one quantity over roll (across) and pitch (up), values
// clipped at the 95th percentile (clippedRange) and coloured by a viridis-like scale, invalid
// cells (a sight misses the Earth) grey and hatched, iso-lines at round levels (marchingSquares)
// with the same levels ticked on the colour legend (none for a residual that is zero to rounding
// everywhere, as the longitudinal one at the edges: both laws solve the rate for it), and the current attitude as a white cross.
// Hovering shows pitch, roll and the value.
#pragma once

#include <QWidget>
#include <memory>
#include <optional>

#include "ui/imv/imv_map_grid.hpp"
#include "ui/imv/marching_squares.hpp"

namespace vizir::ui {

class ImvMapCanvas : public QWidget {
  Q_OBJECT

 public:
  static constexpr double kClipQuantile = 0.95;
  static const QColor kInvalid;
  static const QColor kMarker;

  explicit ImvMapCanvas(QWidget* parent = nullptr);
  QSize sizeHint() const override { return {420, 360}; }

  void setGrid(std::shared_ptr<const ImvMapGrid> grid);
  void setQuantity(ImvMapQuantity q);
  /// The attitude to mark (program angles, deg); nullopt hides the cross.
  void setMarker(std::optional<std::pair<double, double>> pitch_roll_deg);
  /// Text drawn where there is no map (no result, computing, failed).
  void setMessage(const QString& text);

  const std::shared_ptr<const ImvMapGrid>& grid() const { return grid_; }
  ImvMapQuantity quantity() const { return quantity_; }
  const std::optional<std::pair<double, double>>& marker() const { return marker_; }
  ValueRange range() const { return range_; }
  std::vector<double> levels() const { return levels_; }
  /// The residual is zero to rounding (below kFlat_mm_s) everywhere: no scale, no iso-lines.
  bool isFlat() const { return flat_; }
  static constexpr double kFlat_mm_s = 1e-9;
  /// The map's rectangle in widget pixels.
  QRectF plotRect() const;
  /// Pixel of (pitch, roll) in degrees: cell centres at the grid's samples.
  QPointF toPixel(double pitch_deg, double roll_deg) const;
  /// (row, column) of the cell under a pixel.
  std::optional<std::pair<int, int>> cellAt(const QPointF& px) const;
  /// "pitch …°, roll …°: value" of the cell under a pixel ("" off the map).
  QString hoverText(const QPointF& px) const;
  /// Colour of a value within the current range (clipped at its ends).
  QColor colourOf(double value) const;
  static QColor scaleColour(double fraction);
  static QString quantityLabel(ImvMapQuantity q);

 protected:
  void paintEvent(QPaintEvent*) override;
  void mouseMoveEvent(QMouseEvent* e) override;

 private:
  void refresh();
  std::shared_ptr<const ImvMapGrid> grid_;
  ImvMapQuantity quantity_ = ImvMapQuantity::Transverse;
  bool flat_ = false;
  std::optional<std::pair<double, double>> marker_;
  QString message_;
  std::vector<double> values_;
  std::vector<bool> valid_;
  ValueRange range_;
  std::vector<double> levels_;
  std::vector<std::vector<IsoSegment>> contours_;  ///< one list a level
};

}  // namespace vizir::ui
