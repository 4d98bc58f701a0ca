#include "bench/target_instructions.h"

#include <stdexcept>

#include <gtest/gtest.h>

namespace radbake::bench {
namespace {

// The section as `radbake bake --target qemu:m3 --count-instructions` writes it into report.json.
const char* const kCountedReport = R"({
  "scene": {"patches": 90},
  "solve": {"shots": 412, "stop": "converged",
            "instructions": {"total": 98765432, "per_shot_median": 2345.5, "shots_counted": 412,
                             "ticks_per_instruction": 1, "method": "qemu -icount shift=0, SysTick"}}
})";

TEST(TargetInstructions, AreReadFromTheSolveSection) {
  const std::optional<TargetInstructions> t = read_target_instructions(nlohmann::json::parse(kCountedReport));
  ASSERT_TRUE(t.has_value());
  EXPECT_EQ(t->total, 98765432u);
  EXPECT_EQ(t->per_shot_median, 2345.5);
  EXPECT_EQ(t->shots_counted, 412u);
  EXPECT_EQ(t->ticks_per_instruction, 1.0);
  EXPECT_EQ(t->method, "qemu -icount shift=0, SysTick");
}

TEST(TargetInstructions, AreAbsentWhenTheBakeDidNotCount) {
  EXPECT_FALSE(read_target_instructions(nlohmann::json::parse(R"({"solve": {"shots": 3}})")).has_value());
  EXPECT_FALSE(read_target_instructions(nlohmann::json::parse(R"({"scene": {}})")).has_value());
}

TEST(TargetInstructions, ABrokenSectionIsAnErrorNamingTheKey) {
  nlohmann::json r = nlohmann::json::parse(kCountedReport);
  r["solve"]["instructions"].erase("total");
  try {
    read_target_instructions(r);
    FAIL() << "a section without total was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("'total'"), std::string::npos) << e.what();
  }
  r = nlohmann::json::parse(kCountedReport);
  r["solve"]["instructions"]["total"] = -5;
  EXPECT_THROW(read_target_instructions(r), std::runtime_error);
  r = nlohmann::json::parse(kCountedReport);
  r["solve"]["instructions"]["method"] = 3;
  EXPECT_THROW(read_target_instructions(r), std::runtime_error);
}

}  // namespace
}  // namespace radbake::bench
