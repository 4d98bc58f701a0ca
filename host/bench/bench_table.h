// bench.csv (for scripts and the plot) and bench.md (for people and the README): the same rows, the
// same columns, in the sweep's order.
#pragma once

#include <ostream>
#include <span>

#include "bench/bench_row.h"

namespace radbake::bench {

// The CSV's first line; exposed so tests and readers check against one spelling.
extern const char* const kBenchCsvHeader;

void write_bench_csv(std::ostream& out, std::span<const BenchRow> rows);
void write_bench_markdown(std::ostream& out, std::span<const BenchRow> rows);

}  // namespace radbake::bench
