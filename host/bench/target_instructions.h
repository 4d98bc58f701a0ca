// The instructions a target spent on its solve, when the bake counted them (`radbake bake --target
// qemu:BOARD --count-instructions`, QEMU's -icount): report.json's solve.instructions section.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

namespace radbake::bench {

struct TargetInstructions {
  std::uint64_t total = 0;     // over the whole solve
  double per_shot_median = 0;  // median over the shots counted
  std::uint64_t shots_counted = 0;
  double ticks_per_instruction = 0;  // the counter's scale (SysTick ticks under -icount)
  std::string method;                // how they were counted, as the bake states it
};

// Absent when the report has no solve.instructions (the bake did not count). Throws
// std::runtime_error naming the key when the section is there but a field is missing or of the
// wrong type: a report from another version, not a point without counts.
std::optional<TargetInstructions> read_target_instructions(const nlohmann::json& report);

}  // namespace radbake::bench
