// The firmware's fixed-point Southwell core run in-process on a quantised scene: the host-side
// twin of a resident target, used by tests, benchmarks and the demo.
#pragma once

#include <cstdint>
#include <vector>

#include "fixed/quantise.h"
#include "solver/southwell.h"

namespace radbake {

struct FixedSolveOptions {
  double tolerance = 1e-4;  // fraction of the emitted power left unshot, in [0, 1]
  std::uint32_t max_shots = 1'000'000;
  bool record_shooters = false;  // keep the shooter of every shot (for replays)
  bool lookahead = false;        // choose shooters one shot early (solver_start), as a pipelined target does
};

struct FixedSolveResult {
  std::vector<std::uint32_t> radiosity_lsb;  // [patch · channels + channel]
  std::vector<double> radiosity;             // the same in the scene's units
  std::vector<std::uint32_t> unshot_lsb;     // ΔB left when the solve stopped
  fw::SolveReport report{};
  double unshot_fraction = 0;   // unshot / emitted power
  double residue_fraction = 0;  // energy held below one LSB (Σ A·carry) / emitted power
  std::vector<std::uint16_t> shooters;
};

// Throws std::runtime_error naming the solver's reason if the core refuses the scene.
FixedSolveResult solve_fixed(const QuantisedScene& scene, const FixedSolveOptions& options = {});

// Q0.32 from a fraction in [0, 1], rounded to nearest and clamped.
fraction_q32 to_fraction_q32(double fraction);

}  // namespace radbake
