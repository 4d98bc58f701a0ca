// What a QEMU image prints over semihosting when asked to count (boards/cortex-m-common/main.cpp),
// turned into instructions. Under -icount the virtual clock advances 2^shift ns per instruction,
// so SysTick's ticks over a window are the window's instructions times a ratio r that the boot
// calibration measures, give or take one tick for where in a tick the window starts. With r above
// 2 the nearest whole count is therefore the exact one; each shot is rounded on its own, which a
// sum of ticks could not be, and a window that is not close to a whole count is refused.
//
// Used by `radbake bake --count-instructions` (bake/target_connection.h) and by the QEMU benchmark
// (tests/qemu/qemu_bench.cpp, scripts/bench-qemu): one reading of the counters for both.
#pragma once

#include <cstdint>
#include <istream>
#include <string>
#include <vector>

namespace radbake {

struct ShotCounts {
  std::uint32_t calibration_instructions = 0;  // the boot loop's length
  std::uint32_t calibration_ticks = 0;         // what SysTick counted over it
  std::uint32_t empty_window_ticks = 0;        // a window with nothing in it: the two counter reads
  std::vector<std::uint32_t> shot_ticks;       // one session_poll (one shot) each, in order
  bool has_summary = false;                    // the "radbake-counts" line the end of a solve prints
  std::uint32_t patches = 0, channels = 0, streaming = 0, shots = 0;
};

// Throws std::runtime_error naming `where` and the line for a line it cannot read, and when the
// calibration line is missing.
ShotCounts parse_shot_counts(std::istream& in, const std::string& where);

struct ShotInstructions {
  double ticks_per_instruction = 0;
  std::int64_t empty_window = 0;       // instructions of the empty window, taken off every shot
  std::vector<std::int64_t> per_shot;  // instructions inside session_poll, shot by shot
  double worst_rounding = 0;           // largest |ticks / r − nearest whole count| over the windows
  std::int64_t total() const;
  double median() const;  // of per_shot; 0 without shots
};

// Throws std::runtime_error when r is at most 2 (rounding could not be exact) or a window is
// further than `limit` from a whole count.
ShotInstructions to_instructions(const ShotCounts& counts, double limit = 0.4);

// The instructions of the one solve an image ran since it booted, which took `shots` shots on the
// host's word, at `expected_ticks_per_instruction` (the board's core clock × 2^shift ns). Throws
// std::runtime_error naming `target` when the counts cannot be the solve's: a window per shot and
// the end-of-solve summary saying as many, no shot shorter than the empty window, and the
// calibrated ratio within 10^-4 of the expected one (else SysTick is not on the clock the
// conversion assumes). A broken count is not a result.
ShotInstructions solve_instructions(const ShotCounts& counts, std::uint32_t shots, double expected_ticks_per_instruction,
                                    const std::string& target);

}  // namespace radbake
