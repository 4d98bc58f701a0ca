// A solve entirely in double precision on the host: load, mesh, form factors, then a reference solver
// (reference/reference_solver.h) instead of the quantised fixed-point solve on a target. It makes
// the bench's reference (fine mesh, best form factors, Gauss–Seidel far below any tolerance) and its
// "double solver" point (the bake's settings, the target's rule in doubles).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "bench/bench_row.h"
#include "bench/patch_field.h"
#include "formfactor/method.h"
#include "scene/mesher.h"
#include "scene/scene.h"

namespace radbake::bench {

struct DoubleSolveSpec {
  double patch_size = 0;  // scene units
  FormFactorMethod form_factors;
  std::string solver = "gauss-seidel";  // a reference_solver_names() entry
  double tolerance = 1e-12;             // the solver's relative residual
};

struct DoubleSolve {
  PatchField field;
  // What the field came from, kept so its view can be rendered (reference_view.h).
  scene::Scene scene;
  scene::PatchMesh mesh;
  std::vector<glm::dvec3> radiosity;  // per patch of mesh
  StageSeconds seconds;               // load, mesh, form_factors, solve
  std::int64_t row_ops = 0;
  bool converged = false;
};

// Throws what the scene loader, the form-factor method or the solver throw (bad file, bad
// parameters); and std::runtime_error when the solve does not converge, since the reference must.
DoubleSolve solve_in_double(const std::filesystem::path& scene, const DoubleSolveSpec& spec);

// The scene's mesh scale (Scene::mesh_scale: the bake's patch sizes are shares of it).
double scene_mesh_scale(const std::filesystem::path& scene);

// The scene's extent (Scene::extent, its longest side): a patch size above it keeps every cell.
double scene_extent(const std::filesystem::path& scene);

}  // namespace radbake::bench
