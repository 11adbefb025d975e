// The residual image motion over every detector array at one instant: the sampled pose of the
// route being imaged, and core/imaging's exact IMV (imvAt) at cells along each array. The IMV
// shown is Vx - V* (longitudinal) and Vz (transverse); the smear over the accumulation time, in
// pixels, is core/imaging/image_quality.hpp's: the residual against the line speed the guidance
// commands to the cell's compensation zone (Vx at the zone's centre), Camera::smear_px (002 §1.2,
// to be held to 0.3-0.5 px), the definition of guidance.csv's smear_max_px.
#pragma once

#include <QString>
#include <vector>

#include "ui/worker/mission_computation.hpp"

namespace vizir::ui {

struct ImvCell {
  double x_mm = 0.0, z_mm = 0.0;  ///< focal-plane point (cell centre)
  bool valid = false;             ///< false when the ray misses the Earth
  double dvx_mm_s = 0.0, vz_mm_s = 0.0;  ///< Vx - V*, Vz
  double line_speed_mm_s = 0.0;          ///< the commanded line speed of the cell's zone
  double smear_long_px = 0.0, smear_trans_px = 0.0;  ///< |Vx - V_line|, |Vz| over m T, pixels
};

struct ImvArrayField {
  QString name;
  double x_mm = 0.0, z0_mm = 0.0, z1_mm = 0.0;  ///< the array's line, left to right end
  std::vector<ImvCell> cells;
};

struct ImvField {
  int route = -1;  ///< -1: no route imaged at that time, arrays empty
  double t_s = 0.0;
  std::vector<ImvArrayField> arrays;
  double maxSmearLong_px() const;
  double maxSmearTrans_px() const;
};

constexpr int kImvCellsPerArray = 33;

ImvField imvFieldAt(const ComputeResult& r, double t_s, int cellsPerArray = kImvCellsPerArray);

}  // namespace vizir::ui
