// Scenario file <-> Mission (doc/formats.md §2). Every error names the file, the
// JSON path (RFC 6901 pointer) and what is wrong:
//   mission.json: /routes/2/points_deg/0: latitude 91 is outside [-90, 90]
#pragma once

#include <string>
#include <vector>

#include "core/mission/mission.hpp"
#include "core/util/diagnostic.hpp"
#include "core/util/errors.hpp"

namespace vizir {

/// All problems found in one scenario: as data (code, file, pointer, keyword, text), and each as
/// its full "file: /path: message" line.
class ScenarioError : public InputError {
 public:
  explicit ScenarioError(std::vector<Diagnostic> diagnostics);
  /// Whole-file problems already worded as a line (unreadable file): code File.
  explicit ScenarioError(const std::vector<std::string>& messages);
  const std::vector<std::string>& messages() const { return messages_; }
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  std::vector<Diagnostic> diagnostics_;
  std::vector<std::string> messages_;
};

/// Parses and validates scenario text. `file_label` prefixes every message. Omitted keys take
/// the defaults of doc/formats.md §2. `base_dir`: the folder the files it names are relative to
/// (OrbitSpec::base_dir; "" the working directory). Throws ScenarioError listing every problem.
Mission parseMission(const std::string& text, const std::string& file_label,
                     const std::string& base_dir = "");

/// Reads and parses a file (relative files it names are read from its folder); an unreadable or
/// empty file is a ScenarioError too.
Mission loadMission(const std::string& path);

/// loadMission, and the rule of the commands that compute the routes (check, guidance, simulate,
/// represent, synth-telemetry, render): at least one route, else the ScenarioError
/// "FILE: /routes: the mission has no route to guide". A mission without routes is a draft: the
/// GUI edits and saves it, imv-map and map-frame (which need no route) take it.
Mission loadMissionWithRoutes(const std::string& path);

/// Canonical JSON text (2-space indent, every key written, stable order): parseMission of it
/// gives back an identical Mission, and serialising that gives identical text.
std::string missionToJson(const Mission& m);

/// The text of `m` as a file at `path`: missionToJson with a relative ephemeris file written
/// relative to `path`'s folder (the same file as before).
std::string missionTextAt(const Mission& m, const std::string& path);

/// Writes missionTextAt(m, path) to `path` atomically (temp file + rename).
void saveMission(const Mission& m, const std::string& path);

/// Validates a Mission built in memory (the GUI's edits) with the same rules and messages as
/// parseMission; returns the messages (empty when valid).
std::vector<std::string> validateMission(const Mission& m, const std::string& file_label);
/// The same problems as data.
std::vector<Diagnostic> validateMissionDiagnostics(const Mission& m, const std::string& file_label);

}  // namespace vizir
