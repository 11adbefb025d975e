// Work limits (doc/formats.md): what one scenario or command line may ask of a run, so that every
// accepted input ends in bounded time and memory. `check` applies the scenario's (the JSON pointer
// of the key, exit 2); each command applies those of its options before it computes. README
// "Limits" lists them with what they cost at the limit.
#pragma once

namespace vizir {

/// Nesting depth of arrays and objects in a scenario file (a real one is 6 deep).
constexpr int kMaxJsonDepth = 64;

/// Latest route start_s: 7 days after the epoch (the J2 ephemeris is integrated from the epoch,
/// and a slew holds guidance nodes every 0.5 s across the gap between two routes).
constexpr double kMaxRouteStart_s = 7.0 * 86400.0;
/// duration_s of a route: at least one guidance node step (0.5 s) ... at most a day.
constexpr double kMinRouteDuration_s = 0.5;
constexpr double kMaxRouteDuration_s = 86400.0;

/// camera.focal_length_m at most 100 m and image_speed_mm_s at least 0.01 mm/s: a path route
/// without duration_s is bounded by its length f / (V* 150 km), the span the ephemeris covers.
constexpr double kMaxFocalLength_m = 100.0;
constexpr double kMinImageSpeed_mm_s = 0.01;
/// Strips of one area route (its width across the ground track over a strip's spacing).
constexpr double kMaxAreaStrips = 1000.0;
/// Compensation zones of one detector array (each is evaluated at every sample).
constexpr int kMaxArrayZones = 1000;
/// simulation.step_s and controller.period_s: at least 0.1 ms.
constexpr double kMinSimulationStep_s = 1e-4;
/// RK4 steps of one closed-loop run over the mission (0.76 us each: ~1 min).
constexpr double kMaxSimulationSteps = 1e8;
/// Rows of one output file (guidance, simulate, replay, synthetic telemetry) and rows a
/// simulation keeps in memory.
constexpr double kMaxOutputRows = 1e7;
constexpr double kMaxSimulationRows = 5e6;
/// Runs x steps of a Monte Carlo study (or shard).
constexpr double kMaxMonteCarloSteps = 2e10;
/// Grid points of one IMV map (a side of 1001 samples).
constexpr double kMaxImvMapPoints = 1001.0 * 1001.0;
/// Polynomial intervals of one `vizir-cli represent` (each a 7th-order fit).
constexpr double kMaxFitIntervals = 1e5;
/// Frames of one `vizir-cli render`.
constexpr double kMaxRenderFrames = 1e5;

}  // namespace vizir
