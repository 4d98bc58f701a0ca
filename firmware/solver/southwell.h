// The integer-only Southwell ("progressive refinement", "shooting") radiosity solver.
//
// All state lives in an arena the board hands over (static storage sized at compile time); the
// solver lays out arrays for exactly the scene's patch and channel count, so a grey scene holds
// three times the patches of an RGB one. No heap, no exceptions, no floating point.
//
// Units: radiosity and unshot radiosity in LSBs of the host's scale (fixed_point.h), reflectance
// Q0.16, area in the host's integer unit. "Power" is ΔB·A in LSB·area units, summed over channels.
//
// Rounding: every update is rounded to nearest after adding what the receiver's earlier updates
// could not hold (error feedback). Each receiver keeps that signed remainder, |carry| ≤ ½ LSB, to
// 2^-16 LSB. Without it a shot near the noise floor rounds many small updates up and creates energy,
// and the solve cycles instead of converging; with it the rounding error of a receiver's B
// telescopes to at most ½ LSB over the whole solve, and the energy the LSBs cannot hold is exactly
// Σ A·carry, which the report gives. Each update's exact value is itself taken to the nearest
// 2^-16 LSB first: at most 2^-17 LSB per update that no one accounts for.
//
// Use: solver_init → solver_set_patch for every patch → solver_start → solver_run (or, for a
// session that fetches columns itself, solver_next_shooter + solver_shoot until done).
// A material change re-sets every patch and starts again; the form factors are not the solver's.
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "radbake/fixed_point.h"

namespace radbake::fw {

inline constexpr uint8_t kMaxChannels = 3;

enum class SolverError : uint8_t {
  none = 0,
  bad_patch_count,     // zero patches
  bad_channel_count,   // not 1..kMaxChannels
  arena_too_small,     // the scene does not fit the board's memory
  bad_patch_index,     // index ≥ patch count
  bad_area,            // area zero, or the scene's total above kAreaTotalMax
  bad_emission,        // above kRadiosityCeiling
  not_started,         // solver_start has not succeeded since the last change
  bad_column,          // null mantissas or shift above kColumnShiftMax
  column_unavailable,  // the column source could not supply the shooter's column
};

const char* solver_error_name(SolverError error);

enum class StopReason : uint8_t {
  running = 0,
  converged,   // unshot power at most the tolerance times the emitted power
  shot_limit,  // the shot limit was reached first
  error,       // a column was missing or invalid; see SolveReport::error
};

const char* stop_reason_name(StopReason reason);

// Everything the solve can tell about itself, in integer units the host converts.
struct SolveReport {
  uint32_t shots;
  uint64_t emitted_power;  // Σ E·A at the start
  uint64_t unshot_power;   // Σ ΔB·A now
  int64_t residue_q16;     // Σ A·carry in 2^-16 LSB·area: received energy below one LSB, held back
  uint32_t saturations;    // B or ΔB additions clamped at kRadiosityCeiling
  StopReason stop;
  SolverError error;
};

struct SolveLimits {
  fraction_q32 tolerance;  // stop when unshot ≤ tolerance · emitted
  uint32_t max_shots;
};

// Where the solver gets "the column of shooter i": a resident matrix, or a link to the host.
struct ColumnSource {
  void* context;
  bool (*fetch)(void* context, uint16_t shooter, FormFactorColumn* column);
};

struct Solver {
  uint16_t patch_count;
  uint8_t channel_count;
  bool started;
  uint32_t* area;         // [patch]
  uint32_t* radiosity;    // [patch · channels + channel]
  uint32_t* unshot;       // [patch · channels + channel]
  uint16_t* reflectance;  // [patch · channels + channel], Q0.16
  int16_t* carry;         // [patch · channels + channel], 2^-16 LSB, in [−½, ½) LSB
  uint64_t area_total;
  uint16_t next_shooter;       // patch with the largest unshot power (lowest index on ties)
  uint16_t following_shooter;  // with lookahead, the one after it; else equal to next_shooter
  bool lookahead;
  SolveReport report;
};

// Bytes of arena the solver needs for a scene; 0 when the counts are out of range.
size_t solver_arena_bytes(uint16_t patch_count, uint8_t channel_count);

// Lays the scene's arrays out in the arena and zeroes them. The arena must be 4-byte aligned.
SolverError solver_init(Solver& solver, uint8_t* arena, size_t arena_bytes, uint16_t patch_count, uint8_t channel_count);

// Sets one patch: area, reflectance and emission per channel (channel_count entries each).
// B and ΔB start at the emission.
SolverError solver_set_patch(Solver& solver, uint16_t index, uint32_t area, const uint16_t* reflectance_q16,
                             const uint32_t* emission);

// Checks every patch was set, then computes the emitted power and the first shooter.
//
// lookahead: choose each shooter one shot early. Plain Southwell knows the next shooter only once
// a shot is done, so a target that streams its columns idles while the next column crosses the
// link. With lookahead the shooter after next is the largest unshot power when the current shot
// ends, excluding the one already scheduled; the host can send that column while the target is
// shooting. It changes the shot order (a different, still deterministic solve) for a few more
// shots; see the benchmark. Ignored for a single patch.
SolverError solver_start(Solver& solver, bool lookahead = false);

uint16_t solver_next_shooter(const Solver& solver);
inline uint16_t solver_following_shooter(const Solver& solver) { return solver.following_shooter; }

// True when the solve should stop under the limits; sets report.stop accordingly.
bool solver_done(Solver& solver, const SolveLimits& limits);

// One shot of solver_next_shooter() with its column; selects the next shooter in the same pass.
SolverError solver_shoot(Solver& solver, const FormFactorColumn& column);

// Shoots until solver_done, fetching each column from the source. Bounded by limits.max_shots.
SolverError solver_run(Solver& solver, const SolveLimits& limits, const ColumnSource& source);

inline uint32_t solver_radiosity(const Solver& solver, uint16_t patch, uint8_t channel) {
  return solver.radiosity[static_cast<uint32_t>(patch) * solver.channel_count + channel];
}

}  // namespace radbake::fw
