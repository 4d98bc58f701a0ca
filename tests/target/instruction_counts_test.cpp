// The conversion of an image's SysTick windows into instructions: exact for every phase a window
// can start at when there are more than 2 ticks per instruction, and refused when it cannot be;
// and the check that the counts are those of the solve the host ran.
#include "target/instruction_counts.h"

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
  std::snprintf(line, sizeof line, "radbake-calibration instructions=0x%08x ticks=0x%08x empty_window_ticks=0x%08x \n", 1000000u,
                ticks(1000000, ratio, phase), ticks(5, ratio, phase));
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

TEST(ShotCounts, TheMedianIsOfTheShotsInstructions) {
  ShotInstructions odd;
  odd.per_shot = {900, 100, 500};
  EXPECT_EQ(odd.median(), 500);
  ShotInstructions even;
  even.per_shot = {400, 100, 300, 1000};
  EXPECT_EQ(even.median(), 350);  // between the middle two
  EXPECT_EQ(ShotInstructions{}.median(), 0);
}

// counter_text's summary says 3 shots; a solve of 3 shots at 12.8 ticks per instruction is counted.
TEST(ShotCounts, ASolvesCountsAreItsShotsAtTheBoardsClock) {
  const std::vector<std::int64_t> shots{15449, 30642, 95828};
  std::istringstream in(counter_text(12.8, 0.25, shots));
  const ShotCounts counts = parse_shot_counts(in, "counts.txt");
  const ShotInstructions got = solve_instructions(counts, 3, 12.8, "qemu:m3");
  EXPECT_EQ(got.per_shot, shots);
  EXPECT_EQ(got.median(), 30642);
}

std::string refusal(const ShotCounts& counts, std::uint32_t shots, double ratio) {
  try {
    solve_instructions(counts, shots, ratio, "qemu:m3");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(ShotCounts, CountsThatAreNotTheSolvesAreRefusedAsBroken) {
  std::istringstream in(counter_text(12.8, 0.25, {1000, 2000, 3000}));
  const ShotCounts counts = parse_shot_counts(in, "counts.txt");
  // The host's solve took another number of shots than the image counted windows.
  std::string why = refusal(counts, 4, 12.8);
  EXPECT_NE(why.find("qemu:m3 counted 3 shot windows and its summary 3 shots for a solve of 4 shots"), std::string::npos) << why;
  // A window per shot, but the solve's summary line is missing (the image did not finish it).
  ShotCounts unfinished = counts;
  unfinished.has_summary = false;
  why = refusal(unfinished, 3, 12.8);
  EXPECT_NE(why.find("no summary"), std::string::npos) << why;
  // The summary disagrees with the windows.
  ShotCounts disagreeing = counts;
  disagreeing.shots = 2;
  EXPECT_NE(refusal(disagreeing, 3, 12.8).find("broken"), std::string::npos);
  // SysTick on another clock than the board's: the M0's 4.096 expected, 12.8 calibrated.
  why = refusal(counts, 3, 4.096);
  EXPECT_NE(why.find("not the core clock's 4.096"), std::string::npos) << why;
  // A shot window shorter than the empty one (5 instructions): not a count of anything.
  ShotCounts shorter = counts;
  shorter.shot_ticks[1] = 12;  // about one instruction
  why = refusal(shorter, 3, 12.8);
  EXPECT_NE(why.find("qemu:m3: shot 2 counted -4 instructions, fewer than its empty window"), std::string::npos) << why;
  // Within 10^-4 of the clock is the same clock.
  EXPECT_EQ(refusal(counts, 3, 12.8 * (1 + 5e-5)), "");
}

}  // namespace
}  // namespace radbake
