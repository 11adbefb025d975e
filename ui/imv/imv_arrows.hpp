// Arrows over the IMV heatmap: the residual image motion (dVx along the columns, Vz across; 002
// §4.3) at evenly spaced cells of each array, drawn in the focal plane's screen axes (x up, z to
// the right) from the cell, scaled so that the longest arrow of the field has a given length.
#pragma once

#include <QPointF>
#include <functional>
#include <vector>

#include "ui/imv/imv_field.hpp"

class QPainter;

namespace vizir::ui {

struct ImvArrow {
  double x_mm = 0.0, z_mm = 0.0;         ///< the cell's focal-plane point
  double dvx_mm_s = 0.0, vz_mm_s = 0.0;  ///< its residual IMV
};

/// `per_array` evenly spaced valid cells of each array (both ends and the centre among them when
/// per_array is odd and the array has kImvCellsPerArray cells).
std::vector<ImvArrow> imvArrowSamples(const ImvField& field, int per_array = 7);

/// Screen offset of an arrow's head from its tail: (vz, -dvx) times px_per_mm_s.
QPointF imvArrowOffset(const ImvArrow& a, double px_per_mm_s);

/// Paints the arrows (toScreen maps x_mm, z_mm to pixels) with the longest `longest_px` long;
/// returns the scale in px per mm/s (0 when every residual is zero).
double paintImvArrows(QPainter& p, const std::vector<ImvArrow>& arrows,
                      const std::function<QPointF(double x_mm, double z_mm)>& toScreen, double longest_px);

}  // namespace vizir::ui
