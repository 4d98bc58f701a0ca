// Cut the scene into patches. The mesh's geometry key (the form factors' cache key) is what a
// re-bake compares first: a geometry change redoes everything after this.
#include "bake/display_lightmap.h"
#include "bake/resolved_settings.h"
#include "bake/scene_stage.h"
#include "bake/stage.h"

namespace radbake::bake {
namespace {

StageOutcome mesh(BakeContext& ctx) {
  const LoadedScene& loaded = ctx.artefacts.get<LoadedScene>();
  const ResolvedSettings& settings = ctx.artefacts.get<ResolvedSettings>();
  const MeshedScene& meshed = ctx.artefacts.put(
      run_mesh_stage(ctx.options.scene, loaded.scene, settings.patch_size, settings.contact_grading));
  ctx.artefacts.put(
      GeometryKey{form_factor_stage_key(meshed.form_factor_scene, settings.form_factors), meshed.mesh.patches.size()});
  check_display_lightmap(loaded.scene, meshed.mesh, settings.lightmap);  // --uv scene's refusals come before the solve
  ctx.report.scene = scene_report(ctx.options.scene, loaded, meshed.mesh, settings.patch_size, settings.contact_grading);
  ctx.report.surfaces = surface_reports(loaded.scene, meshed.mesh);
  return {};
}

const StageRegistration kRegistered{{.name = "mesh", .phase = Phase::prepare, .order = 200, .run = mesh}};

}  // namespace
}  // namespace radbake::bake
