// Shared fixtures of the scenario tests.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/mission/mission_json.hpp"

namespace vizir::test {

/// A valid scenario (doc/formats.md §2's example with names and a controller): route 0 a track
/// 535..615 s named "t1", route 1 orthodromic "ortho" from 700 s, route 2 a curve from 900 s.
inline nlohmann::ordered_json baseScenario() {
  return nlohmann::ordered_json::parse(R"({
  "format": "vizir-scenario/1",
  "epoch_utc": "2026-03-20T10:00:00Z",
  "ellipsoid": "wgs84",
  "orbit": { "kind": "circular", "altitude_km": 600.0, "inclination_deg": 97.8,
             "raan_deg": 131.0, "arg_latitude_deg": 0.0 },
  "camera": { "focal_length_m": 6.0, "image_speed_mm_s": 50.0, "pixel_um": 9.0,
              "tdi_stages": 128,
              "arrays": [ { "x_mm": 0.0, "z_mm": 0.0, "half_length_mm": 72.9 } ] },
  "spacecraft": { "inertia_kg_m2": [[0.7, 0.002, 0.005], [0.002, 0.579, 0.009], [0.005, 0.009, 0.5]],
                  "max_torque_N_m": 1e-3, "min_torque_N_m": 1e-7 },
  "controller": { "bandwidth_hz": 0.1, "damping": 0.9, "period_s": 0.1 },
  "routes": [
    { "kind": "track", "name": "t1", "law": "alignment", "start_s": 535.0, "duration_s": 80.0,
      "start_roll_deg": -30.0, "start_pitch_deg": 20.0 },
    { "kind": "orthodromic", "name": "ortho", "law": "optimal", "start_s": 700.0,
      "duration_s": 60.0, "points_deg": [[55.0, 37.0], [56.0, 38.5]] },
    { "kind": "curve", "start_s": 900.0, "points_deg": [[54.0, 36.0], [54.5, 36.8], [55.2, 37.1]] }
  ]
})");
}

/// The messages parseMission reports for `text` (label "m.json"); empty when it is valid.
inline std::vector<std::string> errorsOf(const std::string& text) {
  try {
    parseMission(text, "m.json");
  } catch (const ScenarioError& e) {
    return e.messages();
  }
  return {};
}

/// The same problems as data.
inline std::vector<Diagnostic> diagnosticsOf(const std::string& text) {
  try {
    parseMission(text, "m.json");
  } catch (const ScenarioError& e) {
    return e.diagnostics();
  }
  return {};
}

}  // namespace vizir::test
