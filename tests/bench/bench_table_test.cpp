#include "bench/bench_table.h"

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace radbake::bench {
namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::stringstream s(text);
  for (std::string line; std::getline(s, line);) lines.push_back(line);
  return lines;
}

std::vector<BenchRow> two_rows() {
  BenchRow a;
  a.name = a.value = a.preset = "normal";
  a.knob = "preset";
  a.patches = 153;
  a.seconds = {0.01, 0.02, 1.5, 0.03, 0.25, 0.19, 0.07};  // other: a stage without a column, counted in solution_s
  a.shots = 900;
  a.stop = "converged";
  a.link_bytes = 123456;
  a.link_seconds = 4.5;
  a.projected = {0.2, 3.1};
  a.peak_rss_kib = 2048;
  a.rss_scope = "point";
  a.error = {0.01, 0.02, 0.03, 0.5};
  a.view = ViewDifference{0.04, 0.2, 1000};
  a.instructions = bake::InstructionsReport{123456789, 1234.5, 900, 1, "icount"};
  a.on_front = true;
  BenchRow b;
  b.name = "odd, name";
  b.knob = "solver";
  b.value = "double \"host\"";
  b.rss_scope = "bench";
  return {a, b};
}

TEST(BenchCsv, HasTheHeaderAndOneRowOfEqualWidthPerPoint) {
  std::ostringstream out;
  write_bench_csv(out, two_rows());
  const std::vector<std::string> lines = lines_of(out.str());
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0], kBenchCsvHeader);
  EXPECT_EQ(lines[1],
            "normal,preset,normal,normal,153,0.01,0.02,1.5,0.03,0.25,0.19,0.07,2.07,1.88,900,converged,123456,4.5,0.2,3.1,2048,"
            "point,0.01,0."
            "02,0.03,"
            "0.5,0.04,0.2,123456789,1234.5,1");
  // A point without a view or instruction counts leaves those cells empty, not zero.
  EXPECT_NE(lines[2].find(",0,0,0,0,,,,,0"), std::string::npos) << lines[2];
  // Free text with a separator or a quote is quoted, so the row still splits into the header's cells.
  EXPECT_EQ(lines[2].rfind("\"odd, name\",solver,\"double \"\"host\"\"\",,0,", 0), 0u) << lines[2];
}

TEST(BenchMarkdown, IsATableWithAHeaderASeparatorAndARowPerPoint) {
  std::ostringstream out;
  write_bench_markdown(out, two_rows());
  const std::vector<std::string> lines = lines_of(out.str());
  ASSERT_GE(lines.size(), 4u);
  const auto bars = [](const std::string& l) { return std::count(l.begin(), l.end(), '|'); };
  for (int k = 0; k < 4; ++k)
    EXPECT_EQ(bars(lines[static_cast<std::size_t>(k)]), bars(lines[0])) << lines[static_cast<std::size_t>(k)];
  EXPECT_EQ(lines[1].rfind("| --- |", 0), 0u);
  EXPECT_NE(lines[2].find("| **normal** | preset |"), std::string::npos) << lines[2];     // presets in bold
  EXPECT_NE(lines[2].find("| 1.880 | 2.070 |"), std::string::npos) << lines[2];           // solution and total seconds
  EXPECT_NE(lines[2].find("| 123456 | 0.2 | 3.1 |"), std::string::npos) << lines[2];      // link bytes, USB bulk and HID s
  EXPECT_NE(lines[2].find("●"), std::string::npos);                                       // on the front
  EXPECT_NE(lines[2].find("| 0.04 | 0.2 | 123456789 |"), std::string::npos) << lines[2];  // view and instructions
  EXPECT_NE(lines[3].find("| 0 | 0 |  |  |  |"), std::string::npos) << lines[3];          // none: empty cells
  EXPECT_NE(lines[3].find("0.0†"), std::string::npos) << lines[3];                        // the bench process's peak, marked
}

}  // namespace
}  // namespace radbake::bench
