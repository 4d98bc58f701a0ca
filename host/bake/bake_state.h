// What a bake leaves in its output folder for the next one (DIR/.radbake/state.json), so that a
// re-bake runs only the stages whose inputs changed (DESIGN.md's stage rule):
//   - geometry key: the patches' and occluders' vertices and the form-factor method with its
//     parameters (the form-factor cache key). Changed → everything runs.
//   - solve key: the geometry key, every solved patch's reflectance and emission, the quantisation
//     bits, tolerance, shot limit and target. Changed → solve and display run, form factors are reused.
//   - neither changed → only the display stage runs, from the radiosity kept here.
// A missing, unreadable or foreign state file is simply no state: everything runs.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

namespace radbake::bake {

struct BakeState {
  std::uint64_t geometry_key = 0;
  std::uint64_t solve_key = 0;
  std::vector<glm::dvec3> radiosity;  // per mesh patch
  nlohmann::json report;              // the bake's report.json, whose sections a reuse carries over
};

std::filesystem::path bake_state_path(const std::filesystem::path& dir);
std::optional<BakeState> read_bake_state(const std::filesystem::path& dir);
// Into dir/.radbake/ (created), atomically.
void write_bake_state(const std::filesystem::path& dir, const BakeState& state);

}  // namespace radbake::bake
