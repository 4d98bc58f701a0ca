// The conversion of an image's SysTick windows into instructions: exact for every phase a window
// can start at when there are more than 2 ticks per instruction, and refused when it cannot be.
#include "shot_counts.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace radbake {
namespace {

// What SysTick shows for `instructions` starting `phase` (in [0, 1) of a tick) into a tick, at
// `ratio` ticks per instruction: the ticks crossed, as a down-counter's difference is.
std::uint32_t ticks(std::int64_t instructions, double ratio, double phase) {
  return static_cast<std::uint32_t>(std::floor(phase + instructions * ratio) - std::floor(phase));
}

std::string counter_text(double ratio, double phase, const std::vector<std::int64_t>& shots) {
  std::ostringstream out;
  char line[160];
  std::snprintf(line, sizeof line, "radbake-calibration instructions=0x%08x ticks=0x%08x empty_window_ticks=0x%08x \n",
                1000000u, ticks(1000000, ratio, phase), ticks(5, ratio, phase));
  out << line;
  for (const std::int64_t k : shots) {
    std::snprintf(line, sizeof line, "radbake-shot ticks=0x%08x \n", ticks(k + 5, ratio, phase));
    out << line;
  }
  out << "radbake-counts patches=0x00000048 channels=0x00000003 streaming=0x00000001 shots=0x00000003 ticks=0x00000000 \n";
  return out.str();
}

TEST(ShotCounts, EveryWindowRoundsToItsExactInstructionsWhateverItsPhase) {
  const std::vector<std::int64_t> shots{15449, 30642, 95828};
  for (const double ratio : {12.8, 4.096}) {
    for (double phase = 0; phase < 1; phase += 0.0625) {
      std::istringstream in(counter_text(ratio, phase, shots));
      const ShotCounts counts = parse_shot_counts(in, "counts.txt");
      EXPECT_EQ(counts.shots, 3u);
      EXPECT_EQ(counts.streaming, 1u);
      const ShotInstructions got = to_instructions(counts);
      EXPECT_EQ(got.empty_window, 5);
      EXPECT_EQ(got.per_shot, shots) << "ratio " << ratio << ", phase " << phase;
      EXPECT_EQ(got.total(), 15449 + 30642 + 95828);
      EXPECT_LT(got.worst_rounding, 1 / ratio + 1e-3);
    }
  }
}

TEST(ShotCounts, TooFewTicksPerInstructionIsRefused) {
  std::istringstream in(counter_text(1.6, 0.5, {1000}));  // M3 at shift 5: rounding could be off by one
  const ShotCounts counts = parse_shot_counts(in, "counts.txt");
  EXPECT_THROW(to_instructions(counts), std::runtime_error);
}

TEST(ShotCounts, AWindowFarFromAWholeCountIsRefused) {
  std::string text = counter_text(12.8, 0, {1000});
  text += "radbake-shot ticks=0x00000006 \n";  // 0.47 of an instruction: no whole count is near
  std::istringstream in(text);
  EXPECT_THROW(to_instructions(parse_shot_counts(in, "counts.txt")), std::runtime_error);
}

TEST(ShotCounts, UnreadableLinesAndAMissingCalibrationAreNamed) {
  std::istringstream garbage("radbake-shot ticks=0x00000010 \nhello\n");
  try {
    parse_shot_counts(garbage, "counts.txt");
    FAIL() << "a stray line was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("counts.txt:2: not a counter line"), std::string::npos) << e.what();
  }
  std::istringstream uncalibrated("radbake-shot ticks=0x00000010 \n");
  EXPECT_THROW(parse_shot_counts(uncalibrated, "counts.txt"), std::runtime_error);
}

}  // namespace
}  // namespace radbake
