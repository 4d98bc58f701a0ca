// One measured sweep point: what was run, what it cost, and how wrong it was.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "bake/link_report.h"
#include "bake/solve_stage.h"
#include "bench/field_error.h"
#include "bench/view_difference.h"

namespace radbake::bench {

struct StageSeconds {
  double load = 0, mesh = 0, form_factors = 0, quantise = 0, solve = 0, display = 0;
  // The stages before the display that have no column of their own (a stage added since the
  // columns were chosen: host/bake/README.md); a display stage without one counts in `display`.
  double other = 0;
  double total() const { return solution() + display; }
  // Scene to radiosity, without the lightmaps and view: what the knobs trade (the display stage's
  // cost follows the patch count only, and the double solve has none), so the front is drawn on it.
  double solution() const { return load + mesh + form_factors + quantise + solve + other; }
};

struct BenchRow {
  std::string name, knob, value, preset;
  int patches = 0;
  StageSeconds seconds;
  std::uint64_t shots = 0;         // shots of the target's solve; for the double solve, its row operations
  std::string stop;                // why the solve stopped
  std::uint64_t link_bytes = 0;    // sent to the target; 0 for the double solve
  double link_seconds = 0;         // measured in the link's requests (report.json's link.seconds)
  bake::LinkProjection projected;  // both ways' bytes and the round trips over a board's USB
  long peak_rss_kib = 0;           // peak resident memory of the process that did the point
  std::string rss_scope;           // "point": a child process of its own; "bench": the bench process so far
  FieldError error;
  std::optional<ViewDifference> view;                    // against the reference's view; absent when the point has none
  std::optional<bake::InstructionsReport> instructions;  // when the target counted them (report.json's solve.instructions)
  bool on_front = false;                                 // on the Pareto front of solution seconds against trade_error()

  // The error the front and the plot are drawn on: the view's RMS, what a user sees, which (unlike
  // the per-patch RMS, whose nearest-centroid resampling swings with how a point's patch edges fall
  // against the reference's: 0.35 at extent/16, 0.086 at /20 for a view error of 0.023 and 0.011)
  // follows the solution's quality smoothly. Every sweep row has a view.
  double trade_error() const { return view.value().rms; }
};

}  // namespace radbake::bench
