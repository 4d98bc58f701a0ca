// One measured sweep point: what was run, what it cost, and how wrong it was.
#pragma once

#include <cstdint>
#include <string>

#include "bench/field_error.h"

namespace radbake::bench {

struct StageSeconds {
  double load = 0, mesh = 0, form_factors = 0, quantise = 0, solve = 0, display = 0;
  double total() const { return solution() + display; }
  // Scene to radiosity, without the lightmaps and view: what the knobs trade (the display stage's
  // cost follows the patch count only, and the double solve has none), so the front is drawn on it.
  double solution() const { return load + mesh + form_factors + quantise + solve; }
};

struct BenchRow {
  std::string name, knob, value, preset;
  int patches = 0;
  StageSeconds seconds;
  std::uint64_t shots = 0;       // shots of the target's solve; for the double solve, its row operations
  std::string stop;              // why the solve stopped
  std::uint64_t link_bytes = 0;  // sent to the target; 0 for the double solve
  long peak_rss_kib = 0;         // peak resident memory of the process that did the point
  std::string rss_scope;         // "point": a child process of its own; "bench": the bench process so far
  FieldError error;
  bool on_front = false;         // on the Pareto front of solution seconds against patch RMS error
};

}  // namespace radbake::bench
