// patches.csv: one row per mesh patch, in the scene's units, for people and scripts:
// id,surface,area,cx,cy,cz,nx,ny,nz,emission_r,emission_g,emission_b,reflectance_r,reflectance_g,
// reflectance_b,radiosity_r,radiosity_g,radiosity_b,surface_name (a one-channel solve repeats its
// value). `surface` is the index into the scene's surfaces (report.json's "surfaces"); surface_name,
// last and always in double quotes, is its name as the file gives it (OBJ object or group, glTF
// node or mesh).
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
