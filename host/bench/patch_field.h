// A solved radiosity field as the bench compares it: per patch its surface, area, centroid and RGB
// radiosity. Read from a bake's patches.csv (bake/patch_table.h), or taken from a mesh in memory.
#pragma once

#include <filesystem>
#include <vector>

#include <glm/vec3.hpp>

#include "scene/mesher.h"

namespace radbake::bench {

struct PatchSample {
  int surface = 0;
  double area = 0;
  glm::dvec3 centroid{0};
  glm::dvec3 radiosity{0};
};

using PatchField = std::vector<PatchSample>;

// Throws std::runtime_error naming the file and line for a missing file, a wrong header or a bad row.
PatchField read_patch_field(const std::filesystem::path& patches_csv);

// radiosity[k] belongs to mesh.patches[k]; throws std::invalid_argument when the sizes differ.
PatchField patch_field(const scene::PatchMesh& mesh, const std::vector<glm::dvec3>& radiosity);

}  // namespace radbake::bench
