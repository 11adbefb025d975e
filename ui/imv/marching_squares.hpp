// Iso-lines of a sampled scalar field by marching squares: each grid cell (four neighbouring
// samples) is classified by which corners lie at or above the level, and the line crosses the
// cell's edges where linear interpolation between the corners meets the level. Saddle cells
// (opposite corners on the same side) are resolved by the mean of the four corners. Cells with
// an invalid corner produce nothing. Pure function: grid coordinates in, segments out.
#pragma once

#include <vector>

namespace vizir::ui {

/// A point in grid coordinates: x the column (0 .. nx-1), y the row (0 .. ny-1), fractional.
struct GridPoint {
  double x = 0.0, y = 0.0;
};

struct IsoSegment {
  GridPoint a, b;
};

/// Segments of the `level` iso-line of `values` (row-major, ny rows of nx). `valid` may be empty
/// (every sample valid) or of the same size.
std::vector<IsoSegment> marchingSquares(const std::vector<double>& values, int nx, int ny,
                                        double level, const std::vector<bool>& valid = {});

/// About `count` round levels strictly inside (lo, hi): multiples of 1, 2 or 5 times a power of ten.
std::vector<double> niceLevels(double lo, double hi, int count = 6);

}  // namespace vizir::ui
