// What the bake tests share: the small bake most of them run, and what they read back from a
// bake's folder.
#pragma once

#include <filesystem>
#include <fstream>
#include <optional>
#include <vector>

#include <glm/vec3.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "bake/bake_options.h"
#include "bake/bake_state.h"
#include "test_support.h"

namespace radbake::bake::testing {

// The project's Cornell box, coarse (153 patches) and with few rays, so a bake takes a second.
inline BakeOptions small_bake(const std::filesystem::path& out, const std::filesystem::path& cache) {
  BakeOptions o;
  o.scene = scene::testing::project_scene("cornell-box.obj");
  o.out = out;
  o.patch_size = 140;
  o.ff_samples = 4;
  o.cache_dir = cache;
  return o;
}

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

// A JSON file of a bake's folder (report.json, ...), parsed.
inline nlohmann::json read_json(const std::filesystem::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

}  // namespace radbake::bake::testing
