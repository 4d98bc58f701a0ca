#include "bench/double_solve.h"

#include <chrono>
#include <stdexcept>
#include <utility>

#include "bake/form_factor_stage.h"
#include "bake/scene_stage.h"
#include "bake/solve_problem.h"
#include "reference/reference_solver.h"

namespace radbake::bench {

namespace {
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }
}  // namespace

double scene_extent(const std::filesystem::path& scene) { return bake::run_load_stage(scene, "").scene.extent(); }

double scene_mesh_scale(const std::filesystem::path& scene) { return bake::run_load_stage(scene, "").scene.mesh_scale(); }

DoubleSolve solve_in_double(const std::filesystem::path& scene_path, const DoubleSolveSpec& spec) {
  DoubleSolve out;
  auto start = Clock::now();
  // The bake's stages (bake/scene_stage.h, bake/form_factor_stage.h) up to the solve, so the
  // reference is the scene a bake would solve.
  bake::LoadedScene loaded = bake::run_load_stage(scene_path, "");
  const scene::Scene& scene = loaded.scene;
  out.seconds.load = seconds_since(start);

  start = Clock::now();
  bake::MeshedScene meshed = bake::run_mesh_stage(scene_path, scene, spec.patch_size);
  scene::PatchMesh& mesh = meshed.mesh;
  const FormFactorScene& ff_scene = meshed.form_factor_scene;
  out.seconds.mesh = seconds_since(start);

  // The bake's form-factor stage, without its cache (the bench times every point's form factors,
  // as its bakes run with the cache off) and without the cull (this solve takes every patch).
  bake::FormFactorStageOptions ff_options;
  ff_options.method = spec.form_factors;
  ff_options.use_cache = false;
  ff_options.cull = false;
  const bake::FormFactorStageResult ff = bake::run_form_factor_stage(mesh, ff_scene, ff_options);
  const FormFactorMatrix& f = ff.matrix;
  out.seconds.form_factors = ff.run.seconds;

  start = Clock::now();
  std::vector<int> solved(mesh.patches.size());
  for (std::size_t k = 0; k < solved.size(); ++k) solved[k] = static_cast<int>(k);
  const RadiosityProblem problem = bake::solve_problem(scene, mesh, f, solved);
  ReferenceOptions options;
  options.tolerance = spec.tolerance;
  const ReferenceResult r = make_reference_solver(spec.solver)->solve(problem, options);
  out.seconds.solve = seconds_since(start);
  if (!r.converged)
    throw std::runtime_error(scene_path.string() + ": the " + spec.solver + " solve did not reach " +
                             std::to_string(spec.tolerance) + " in " + std::to_string(r.row_ops) + " row operations");
  out.row_ops = r.row_ops;
  out.converged = r.converged;
  out.radiosity = bake::patch_radiosity(scene, mesh, solved, problem.channel_count, r.radiosity);
  out.field = patch_field(mesh, out.radiosity);
  out.mesh = std::move(mesh);
  out.scene = std::move(loaded.scene);
  return out;
}

}  // namespace radbake::bench
