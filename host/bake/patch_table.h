// patches.csv: one row per mesh patch, in the scene's units, for people and scripts:
// id,surface,area,cx,cy,cz,nx,ny,nz,emission_r,emission_g,emission_b,reflectance_r,reflectance_g,
// reflectance_b,radiosity_r,radiosity_g,radiosity_b (a one-channel solve repeats its value).
#pragma once

#include <ostream>
#include <vector>

#include <glm/vec3.hpp>

#include "scene/mesher.h"
#include "scene/scene.h"

namespace radbake::bake {

void write_patch_table(std::ostream& out, const scene::Scene& scene, const scene::PatchMesh& mesh,
                       const std::vector<glm::dvec3>& radiosity);

}  // namespace radbake::bake
