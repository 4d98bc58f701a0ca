// bench.png: the view's RMS error (BenchRow::trade_error) against solution time (bench_row.h), every point, the Pareto front as a
// line, the presets labelled. Drawn by gnuplot (Debian gnuplot-nox) from a script and data file written beside it (bench.gp,
// bench-plot.dat), so the plot can be re-drawn or restyled by hand.
#pragma once

#include <filesystem>
#include <optional>
#include <span>
#include <string>

#include "bench/bench_row.h"

namespace radbake::bench {

// The gnuplot on PATH, if there is one.
std::optional<std::filesystem::path> find_gnuplot();

// Writes bench.gp and bench-plot.dat into dir (atomically), then runs gnuplot, which writes
// bench.png (through a temporary renamed into place). Throws std::runtime_error naming gnuplot's exit
// and its log (dir/gnuplot.log) when it fails.
void write_pareto_plot(const std::filesystem::path& dir, std::span<const BenchRow> rows, const std::filesystem::path& gnuplot,
                       const std::string& title);

}  // namespace radbake::bench
