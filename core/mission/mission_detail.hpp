// Internals shared by the scenario parser, writer and validator (not for use outside
// core/mission).
#pragma once

#include "core/mission/json_reader.hpp"
#include "core/mission/mission.hpp"

namespace vizir::mission_detail {

/// Parses scenario text into `m` (defaults where keys are omitted), recording structural
/// problems: syntax, types, unknown or missing keys, unknown enum names.
void parseInto(const std::string& text, Mission& m, Diagnostics& d, bool& have_document);

/// Checks the values of `m` (ranges, cross-field rules); see the rule list in
/// mission_validate.cpp. Paths are those the keys have in the file.
void validateInto(const Mission& m, Diagnostics& d);

/// The folder of a scenario file ("." for a bare name): base_dir of what it names.
std::string folderOf(const std::string& scenario_path);

/// `o` as a scenario in `folder` names it: base_dir = folder, a relative ephemeris_file
/// re-expressed relative to it (so that saving elsewhere keeps pointing at the same file).
OrbitSpec rebasedOrbit(const OrbitSpec& o, const std::string& folder);

}  // namespace vizir::mission_detail
