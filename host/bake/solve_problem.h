// Between the meshed scene and the solver: the radiosity system of the patches that are solved, and
// the per-patch result spread back over every patch of the mesh.
#pragma once

#include <vector>

#include <glm/vec3.hpp>

#include "formfactor/patch_geometry.h"
#include "problem/radiosity_problem.h"
#include "scene/mesher.h"
#include "scene/scene.h"

namespace radbake::bake {

// The system over the patches in `solved` (mesh patch indices, ascending): their areas, materials
// (one channel for a grey mesh, else RGB) and the sub-matrix of F. Throws std::invalid_argument for
// an index out of range or a matrix of the wrong size.
RadiosityProblem solve_problem(const scene::Scene& scene, const scene::PatchMesh& mesh, const FormFactorMatrix& f,
                               const std::vector<int>& solved);

// Radiosity of every mesh patch as RGB: solved patches from `radiosity` ([solved index · channels +
// channel], one channel repeated three times), the others (culled: they see nothing and nothing sees
// them) their own emission, which is all they can have.
std::vector<glm::dvec3> patch_radiosity(const scene::Scene& scene, const scene::PatchMesh& mesh, const std::vector<int>& solved,
                                        int channels, const std::vector<double>& radiosity);

// Per-patch material values as RGB, for tables (a textured patch's reflectance is its own).
glm::dvec3 patch_reflectance(const scene::Scene& scene, const scene::Patch& patch);
glm::dvec3 patch_emission(const scene::Scene& scene, const scene::Patch& patch);

}  // namespace radbake::bake
