// Internals shared by the scenario parser, writer and validator (not for use outside
// core/mission).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "core/mission/json_reader.hpp"
#include "core/mission/mission.hpp"

namespace vizir::mission_detail {

/// Parses scenario text into `m` (defaults where keys are omitted), recording structural
/// problems: syntax, types, unknown or missing keys, unknown enum names.
void parseInto(const std::string& text, Mission& m, Diagnostics& d, bool& have_document);

/// Parses JSON text, recording whole-file problems (empty, nested beyond kMaxJsonDepth, syntax
/// at its line and column, a number beyond a double) and duplicate keys; false when there is no
/// document.
bool parseJsonDocument(const std::string& text, Json& doc, Diagnostics& d);

/// Checks the values of `m` (ranges, cross-field rules); see the rule list in
/// mission_validate.cpp. Paths are those the keys have in the file.
void validateInto(const Mission& m, Diagnostics& d);

/// Where target i's field is in the file being read (field "" the target itself, "name",
/// "priority", "point", "polygon"): the scenario's /targets/i/..., or a GeoJSON feature's members.
using TargetPointer = std::function<std::string(size_t index, const char* field)>;

/// The value rules of targets (mission_validate.cpp's list), for the scenario and GeoJSON alike.
void validateTargets(const std::vector<TargetSpec>& targets, const TargetPointer& where,
                     Diagnostics& d);

/// The whole text of an input file (scenario, GeoJSON); ScenarioError naming the file when it is
/// missing, a directory, or unreadable.
std::string readInputText(const std::string& path);

/// The folder of a scenario file ("." for a bare name): base_dir of what it names.
std::string folderOf(const std::string& scenario_path);

/// `o` as a scenario in `folder` names it: base_dir = folder, a relative ephemeris_file
/// re-expressed relative to it (so that saving elsewhere keeps pointing at the same file).
OrbitSpec rebasedOrbit(const OrbitSpec& o, const std::string& folder);

}  // namespace vizir::mission_detail
