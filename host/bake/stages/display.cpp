// What a bake shows from the radiosity: lightmaps, the view, scene.glb and patches.csv. It never
// looks at form factors or the target, which is why a view change re-runs only this.
#include "bake/display_stage.h"
#include "bake/element_stage.h"
#include "bake/patch_table.h"
#include "bake/resolved_settings.h"
#include "bake/scene_stage.h"
#include "bake/stage.h"
#include "io/atomic_file.h"

namespace radbake::bake {
namespace {

StageOutcome display(BakeContext& ctx) {
  const scene::Scene& scene = ctx.artefacts.get<LoadedScene>().scene;
  // A two-level solve's radiosity is per element: the elements are what is shown.
  const scene::PatchMesh& mesh = ctx.artefacts.has<ElementedScene>() ? ctx.artefacts.get<ElementedScene>().elements.mesh
                                                                     : ctx.artefacts.get<MeshedScene>().mesh;
  const std::vector<glm::dvec3>& radiosity = ctx.artefacts.get<PatchRadiosity>().rgb;
  ctx.report.display = write_display(ctx.out, scene, mesh, radiosity,
                                     {ctx.options.camera, ctx.artefacts.get<ResolvedSettings>().lightmap});
  write_file_atomically(ctx.out / "patches.csv", [&](std::ostream& s) { write_patch_table(s, scene, mesh, radiosity); });
  return {};
}

const StageRegistration kRegistered{{.name = "display", .phase = Phase::display, .order = 100, .run = display}};

}  // namespace
}  // namespace radbake::bake
