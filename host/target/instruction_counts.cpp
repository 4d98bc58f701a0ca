#include "target/instruction_counts.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numeric>
#include <sstream>
#include <stdexcept>

namespace radbake {
namespace {

// The value of "name=0x..." in a line, or false.
bool field(const std::string& line, const std::string& name, std::uint32_t* value) {
  const std::string key = " " + name + "=0x";
  const std::size_t at = (" " + line).find(key);
  if (at == std::string::npos) return false;
  const char* begin = line.c_str() + at + key.size() - 1;
  char* end = nullptr;
  const unsigned long parsed = std::strtoul(begin, &end, 16);
  if (end == begin || parsed > 0xFFFFFFFFul) return false;
  *value = static_cast<std::uint32_t>(parsed);
  return true;
}

}  // namespace

ShotCounts parse_shot_counts(std::istream& in, const std::string& where) {
  ShotCounts counts;
  bool calibrated = false;
  int number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    const auto bad = [&](const char* what) {
      return std::runtime_error(where + ":" + std::to_string(number) + ": " + what + ": '" + line + "'");
    };
    std::uint32_t value = 0;
    if (line.rfind("radbake-shot ", 0) == 0) {
      if (!field(line, "ticks", &value)) throw bad("a shot line without ticks");
      counts.shot_ticks.push_back(value);
    } else if (line.rfind("radbake-calibration ", 0) == 0) {
      if (!field(line, "instructions", &counts.calibration_instructions) || !field(line, "ticks", &counts.calibration_ticks) ||
          !field(line, "empty_window_ticks", &counts.empty_window_ticks))
        throw bad("a calibration line without instructions, ticks and empty_window_ticks");
      calibrated = true;
    } else if (line.rfind("radbake-counts ", 0) == 0) {
      if (!field(line, "patches", &counts.patches) || !field(line, "channels", &counts.channels) ||
          !field(line, "streaming", &counts.streaming) || !field(line, "shots", &counts.shots))
        throw bad("a summary line without patches, channels, streaming and shots");
      counts.has_summary = true;
    } else if (!line.empty()) {
      throw bad("not a counter line");
    }
  }
  if (!calibrated) throw std::runtime_error(where + ": no calibration line (was the image started with counting on?)");
  if (counts.calibration_instructions == 0 || counts.calibration_ticks == 0)
    throw std::runtime_error(where + ": SysTick did not advance over the calibration loop (no core clock?)");
  return counts;
}

std::int64_t ShotInstructions::total() const { return std::accumulate(per_shot.begin(), per_shot.end(), std::int64_t{0}); }

double ShotInstructions::median() const {
  if (per_shot.empty()) return 0;
  std::vector<std::int64_t> sorted = per_shot;
  std::sort(sorted.begin(), sorted.end());
  const std::size_t half = sorted.size() / 2;
  if (sorted.size() % 2) return static_cast<double>(sorted[half]);
  return (static_cast<double>(sorted[half - 1]) + static_cast<double>(sorted[half])) / 2;
}

ShotInstructions to_instructions(const ShotCounts& counts, double limit) {
  ShotInstructions out;
  out.ticks_per_instruction = static_cast<double>(counts.calibration_ticks) / counts.calibration_instructions;
  const double r = out.ticks_per_instruction;
  if (r <= 2.0) {
    std::ostringstream what;
    what << r << " SysTick ticks per instruction: at most 2, so a window's count is not exact (raise -icount shift)";
    throw std::runtime_error(what.str());
  }
  const auto whole = [&](std::uint32_t ticks) {
    const double exact = ticks / r;
    const double nearest = std::round(exact);
    out.worst_rounding = std::max(out.worst_rounding, std::abs(exact - nearest));
    return static_cast<std::int64_t>(nearest);
  };
  out.empty_window = whole(counts.empty_window_ticks);
  for (std::size_t k = 0; k < counts.shot_ticks.size(); ++k)
    out.per_shot.push_back(whole(counts.shot_ticks[k]) - out.empty_window);
  if (out.worst_rounding > limit) {
    std::ostringstream what;
    what << "a window is " << out.worst_rounding << " instructions from a whole count (limit " << limit
         << "): the counter wrapped or the clock changed";
    throw std::runtime_error(what.str());
  }
  return out;
}

ShotInstructions solve_instructions(const ShotCounts& counts, std::uint32_t shots, double expected_ticks_per_instruction,
                                    const std::string& target) {
  if (counts.shot_ticks.size() != shots || !counts.has_summary || counts.shots != shots)
    throw std::runtime_error(
        target + " counted " + std::to_string(counts.shot_ticks.size()) + " shot windows" +
        (counts.has_summary ? " and its summary " + std::to_string(counts.shots) + " shots" : " and no summary") +
        " for a solve of " + std::to_string(shots) + " shots: the instruction count is broken");
  ShotInstructions out = to_instructions(counts);
  for (std::size_t k = 0; k < out.per_shot.size(); ++k)
    if (out.per_shot[k] < 0)
      throw std::runtime_error(target + ": shot " + std::to_string(k + 1) + " counted " + std::to_string(out.per_shot[k]) +
                               " instructions, fewer than its empty window: the instruction count is broken");
  if (std::abs(out.ticks_per_instruction / expected_ticks_per_instruction - 1) > 1e-4) {
    std::ostringstream what;
    what << target << ": SysTick counted " << out.ticks_per_instruction << " ticks per instruction, not the core clock's "
         << expected_ticks_per_instruction << ": the instruction count is broken";
    throw std::runtime_error(what.str());
  }
  return out;
}

}  // namespace radbake
