// What the bake tests read back from a bake's folder.
#pragma once

#include <filesystem>
#include <optional>
#include <vector>

#include <glm/vec3.hpp>
#include <gtest/gtest.h>

#include "bake/bake_state.h"

namespace radbake::bake::testing {

// The radiosity a bake left in its folder's state, per patch (a test failure and nothing when the
// folder has no state).
inline std::vector<glm::dvec3> radiosity_of(const std::filesystem::path& out) {
  std::optional<BakeState> s = read_bake_state(out);
  if (!s) {
    ADD_FAILURE() << "no bake state in " << out;
    return {};
  }
  return std::move(s->radiosity);
}

}  // namespace radbake::bake::testing
