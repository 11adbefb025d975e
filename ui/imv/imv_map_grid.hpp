// The `vizir-cli imv-map` rows (core/guidance/optimal/imv_map.hpp, seed 002 figs 5.1-5.10) as a
// grid for the IMV maps view: pitch alpha along the rows (from -G up), roll beta along the
// columns (from -G), one quantity at a time. The residual at the reference array's edges is the
// larger magnitude of the two ends (z - lambda, z + lambda), in mm/s; the yaw is the law's yaw
// (for the optimal law, the optimal yaw psi of eq 5.1). Also the colour range (clipped at a
// percentile so one outlier does not wash out the colours) and the angle <-> cell mapping.
#pragma once

#include <vector>

#include "core/guidance/optimal/imv_map.hpp"

namespace vizir::ui {

enum class ImvMapQuantity { Longitudinal, Transverse, Yaw };

struct ImvMapGrid {
  MapLaw law = MapLaw::Optimal;
  double t_s = 0.0;
  double grid_deg = 0.0, step_deg = 1.0;
  int n = 0;                 ///< samples a side (rows = columns)
  std::vector<ImvMapRow> rows;  ///< computeImvMap's, pitch-major

  bool empty() const { return n == 0; }
  /// Sample angles of row i / column j.
  double pitchOf(int i) const { return -grid_deg + i * step_deg; }
  double rollOf(int j) const { return -grid_deg + j * step_deg; }
  /// Fractional (column, row) of an angle pair: column = (roll + G) / S, row = (pitch + G) / S.
  double columnOf(double roll_deg) const { return (roll_deg + grid_deg) / step_deg; }
  double rowOf(double pitch_deg) const { return (pitch_deg + grid_deg) / step_deg; }
  const ImvMapRow& at(int i, int j) const { return rows[static_cast<size_t>(i) * n + j]; }

  /// Row-major values of the quantity (NaN where invalid) and the validity flags.
  std::vector<double> values(ImvMapQuantity q) const;
  std::vector<bool> valid() const;
};

/// The quantity at one row (NaN when the row is invalid).
double imvMapValue(const ImvMapRow& row, ImvMapQuantity q);

ImvMapGrid makeImvMapGrid(std::vector<ImvMapRow> rows, const ImvMapOptions& options);

struct ValueRange {
  double lo = 0.0, hi = 1.0;
};

/// The colour range of the finite values: from the `1 - upper` to the `upper` quantile
/// (nearest rank) of the values; {0, 1} when there are none; widened when flat.
ValueRange clippedRange(const std::vector<double>& values, double upper = 0.95);

}  // namespace vizir::ui
