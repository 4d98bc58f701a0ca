#include "bench/target_instructions.h"

#include <stdexcept>

namespace radbake::bench {

std::optional<TargetInstructions> read_target_instructions(const nlohmann::json& report) {
  if (!report.contains("solve") || !report["solve"].contains("instructions")) return std::nullopt;
  const nlohmann::json& j = report["solve"]["instructions"];
  const auto field = [&](const char* key) -> const nlohmann::json& {
    if (!j.is_object() || !j.contains(key))
      throw std::runtime_error(std::string("report.json: solve.instructions has no '") + key + "'");
    return j[key];
  };
  const auto number = [&](const char* key, bool whole) {
    const nlohmann::json& v = field(key);
    if (whole ? !v.is_number_unsigned() : !v.is_number())
      throw std::runtime_error(std::string("report.json: solve.instructions.") + key + " is " + v.dump() +
                               (whole ? ", not a count" : ", not a number"));
    return v;
  };
  TargetInstructions t;
  t.total = number("total", true).get<std::uint64_t>();
  t.per_shot_median = number("per_shot_median", false).get<double>();
  t.shots_counted = number("shots_counted", true).get<std::uint64_t>();
  t.ticks_per_instruction = number("ticks_per_instruction", false).get<double>();
  const nlohmann::json& method = field("method");
  if (!method.is_string()) throw std::runtime_error("report.json: solve.instructions.method is " + method.dump() + ", not text");
  t.method = method.get<std::string>();
  return t;
}

}  // namespace radbake::bench
