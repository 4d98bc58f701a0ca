// The bake's stage list (bake/stage.h): the built-in stages in the order the stage rule needs, and
// registration mistakes refused by name.
#include "bake/stage.h"

#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace radbake::bake {
namespace {

std::vector<std::string> names(Phase phase) {
  std::vector<std::string> out;
  for (const Stage* s : stages_of(phase)) out.emplace_back(s->name);
  return out;
}

TEST(BakeStages, TheBuiltInStagesRunInTheirPhasesInOrder) {
  EXPECT_EQ(names(Phase::prepare), (std::vector<std::string>{"load", "mesh", "elements"}));
  EXPECT_EQ(names(Phase::solve),
            (std::vector<std::string>{"capacity", "form_factors", "element_rows", "quantise", "solve", "gather"}));
  EXPECT_EQ(names(Phase::display), (std::vector<std::string>{"display"}));
  EXPECT_NO_THROW(check_stages(registered_stages()));
}

StageOutcome nothing(BakeContext&) { return {}; }
void no_key(const BakeContext&, Fnv1a&) {}

std::string refusal(const std::vector<Stage>& stages) {
  try {
    check_stages(stages);
  } catch (const std::logic_error& e) {
    return e.what();
  }
  return "";
}

TEST(BakeStages, RegistrationMistakesAreRefusedByName) {
  const Stage a{.name = "a", .phase = Phase::solve, .order = 1, .run = nothing};
  EXPECT_EQ(refusal({a, {.name = "a", .phase = Phase::solve, .order = 2, .run = nothing}}), "two bake stages are named a");
  EXPECT_EQ(refusal({a, {.name = "b", .phase = Phase::solve, .order = 1, .run = nothing}}), "bake stages a and b share a place");
  EXPECT_EQ(refusal({a, {.name = "b", .phase = Phase::display, .order = 1, .run = nothing}}), "");  // another phase
  EXPECT_EQ(refusal({{.name = "c", .phase = Phase::solve, .order = 1, .run = nothing, .section = "x"},
                     {.name = "d", .phase = Phase::solve, .order = 2, .run = nothing, .section = "x"}}),
            "bake stages c and d write the same report section");
  EXPECT_EQ(refusal({{.name = "e", .phase = Phase::solve, .order = 1}}), "bake stage e has nothing to run");
  EXPECT_EQ(refusal({{.name = "f", .phase = Phase::display, .order = 1, .run = nothing, .section = "solve"}}),
            "bake stage f's section \"solve\" is one of report.json's own keys");
  EXPECT_EQ(refusal({{.name = "g", .phase = Phase::display, .order = 1, .run = nothing, .key = no_key}}),
            "bake stage g keys or reuses outside the solve phase");
  EXPECT_EQ(refusal({{.phase = Phase::solve, .order = 1, .run = nothing}}), "a bake stage has no name");
}

}  // namespace
}  // namespace radbake::bake
