#include "bake/baker.h"

#include <chrono>
#include <stdexcept>

#include "bake/bake_state.h"
#include "bake/capacity_check.h"
#include "bake/output_inputs.h"
#include "bake/patch_table.h"
#include "bake/resolved_settings.h"
#include "bake/solve_problem.h"
#include "bake/stage_rule.h"
#include "io/atomic_file.h"
#include "io/interruption.h"
#include "io/staged_directory.h"

namespace radbake::bake {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// What the stages after the mesh read: the options, the settled numbers and the meshed scene.
struct MeshedBake {
  const BakeOptions& options;
  const ResolvedSettings& settings;
  const scene::Scene& scene;
  const MeshedScene& meshed;
  std::uint64_t geometry_key;
};

// Form factors (from the cache when only materials changed), cull, quantise and solve on the
// target: what a bake runs unless the folder's last bake solved the same. Returns every mesh
// patch's radiosity; fills the report's solve sections and warnings.
std::vector<glm::dvec3> solve_afresh(const MeshedBake& b, std::unique_ptr<ResidentTarget>& resident, BakeReport& report,
                                     std::vector<std::string>& warnings) {
  const BakeOptions& o = b.options;
  const auto progress = [&o](const char* stage) {
    return [&o, stage](double f) {
      throw_if_interrupted();  // a stop signal ends the stage here (from any worker thread)
      if (o.progress) o.progress(stage, f);
    };
  };
  const scene::PatchMesh& mesh = b.meshed.mesh;
  // A scene the target cannot hold is refused now, from the mesh and the handshake, not after the
  // form factors; the connection is the one the solve then uses.
  const TargetChoice target{o.target, o.emulator_args, o.count_instructions};
  check_capacity(connect_target(resident, target, target_identity(o)).hello(), b.scene, mesh, o.mode);
  const FormFactorStageResult ff = run_form_factor_stage(mesh, b.meshed.form_factor_scene,
                                                         {.method = b.settings.form_factors,
                                                          .use_cache = o.use_cache,
                                                          .cache_dir = o.cache_dir,
                                                          .progress = progress("form factors")});
  if (!ff.not_cached.empty()) warnings.push_back("form factors not cached: " + ff.not_cached);
  const bool hit = ff.cache == CacheOutcome::hit;
  report.stages.add("form_factors", !hit, ff.seconds, hit ? "from the form-factor cache" : "");
  report.form_factors = form_factor_report(ff, b.settings.form_factors);
  // Patches that see nothing (and so are seen by nothing) leave the solve: B = E for them.
  const std::vector<int>& solved = ff.cull->kept;
  report.scene.patches_solved = solved.size();
  report.scene.culled = cull_report(*ff.cull, b.scene);
  for (const CulledSurfaceReport& c : report.scene.culled->by_surface)
    report.surfaces.at(static_cast<std::size_t>(c.surface)).culled = static_cast<std::size_t>(c.patches);
  if (solved.empty()) throw std::invalid_argument(o.scene.string() + ": no patch sees another: nothing to solve");

  auto start = Clock::now();
  QuantiseStageResult q = run_quantise_stage({.scene = b.scene,
                                              .mesh = mesh,
                                              .form_factors = ff.matrix,
                                              .solved = solved,
                                              .form_factor_bits = b.settings.form_factor_bits,
                                              .method_key = ff.method_key,
                                              .stats = ff.stats});
  report.quantisation = q.report;
  report.normalisation = q.normalisation;
  if (!q.normalisation.warning.empty()) warnings.push_back(q.normalisation.warning);
  report.stages.add("quantise", true, seconds_since(start));

  start = Clock::now();
  const SolveStageResult s = run_solve_stage(resident,
                                             {.target = target,
                                              .identity = target_identity(o),
                                              .mode = o.mode,
                                              .geometry_key = b.geometry_key,
                                              .tolerance = b.settings.tolerance,
                                              .max_shots = b.settings.max_shots,
                                              .progress = progress("solve")},
                                             std::move(q.quantised));
  report.target = s.target;
  report.solve = s.solve;
  report.link = s.link;
  report.stages.add("solve", true, seconds_since(start),
                    s.form_factors_kept ? "materials only: form factors kept on the target" : "");
  return patch_radiosity(b.scene, mesh, solved, q.channel_count, s.radiosity);
}

}  // namespace

Baker::Baker() = default;
Baker::~Baker() = default;

BakeResult Baker::bake(const BakeOptions& o) {
  // A target that cannot do what is asked fails before the expensive stages.
  check_target_choice({o.target, o.emulator_args, o.count_instructions});
  BakeResult result;
  BakeReport& report = result.report;

  // Load and mesh: always, they are how a re-bake learns what changed.
  auto start = Clock::now();
  const LoadedScene loaded = run_load_stage(o.scene, o.units);
  const scene::Scene& scene = loaded.scene;
  check_output_keeps_inputs(o.out, scene);  // before anything is computed or written
  const ResolvedSettings settings = resolve_settings(o, scene);
  report.stages.add("load", true, seconds_since(start));
  start = Clock::now();
  const MeshedScene meshed = run_mesh_stage(o.scene, scene, settings.patch_size);
  const scene::PatchMesh& mesh = meshed.mesh;
  const std::uint64_t geometry_key = form_factor_stage_key(meshed.form_factor_scene, settings.form_factors);
  const std::uint64_t this_solve_key = solve_key(geometry_key, scene, mesh, settings, o);
  report.stages.add("mesh", true, seconds_since(start));
  throw_if_interrupted();
  result.warnings = loaded.warnings;
  report.scene = scene_report(o.scene, loaded, mesh, settings.patch_size);
  report.surfaces = surface_reports(scene, mesh);
  report.quality = to_string(o.quality);

  // The output folder first: an unwritable one fails before the expensive stages.
  StagedDirectory out(o.out);
  result.out = out.target();
  if (out.reclaimed())
    result.warnings.push_back("removed " + std::to_string(out.reclaimed()) + " staging folder" +
                              (out.reclaimed() == 1 ? "" : "s") + " left beside " + out.target().string() + " by stopped bakes");
  const std::optional<BakeState> previous = read_bake_state(out.target());
  std::vector<glm::dvec3> radiosity;
  if (solve_reusable(previous, geometry_key, this_solve_key, mesh.patches.size()) && report.reuse_solve_of(previous->report)) {
    radiosity = previous->radiosity;
  } else {
    radiosity = solve_afresh({o, settings, scene, meshed, geometry_key}, resident_, report, result.warnings);
  }

  // Display, and the tables.
  throw_if_interrupted();
  start = Clock::now();
  report.display = write_display(out.path(), scene, mesh, radiosity, {o.camera, settings.lightmap_texels_per_patch});
  write_file_atomically(out.path() / "patches.csv", [&](std::ostream& s) { write_patch_table(s, scene, mesh, radiosity); });
  report.stages.add("display", true, seconds_since(start));

  const nlohmann::json report_json = report.to_json();
  write_file_atomically(out.path() / "report.json", [&](std::ostream& s) { s << report_json.dump(2) << '\n'; });
  write_bake_state(out.path(), {geometry_key, this_solve_key, radiosity, report_json});
  throw_if_interrupted();  // a stop asked for before this point leaves the folder as it was
  out.commit();
  return result;
}

}  // namespace radbake::bake
