// guidance.csv (doc/formats.md §4.2): the contract's columns, then ours (README "Output columns").
#pragma once

#include <string>
#include <vector>

#include "core/guidance/guidance_plan.hpp"
#include "core/io/csv_writer.hpp"

namespace vizir {

const std::vector<std::string>& guidanceCsvColumns();
CsvRow guidanceCsvRow(const GuidanceSample& s, const Camera& camera);

}  // namespace vizir
