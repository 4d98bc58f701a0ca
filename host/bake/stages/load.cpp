// Load the scene file and settle the numbers every later stage uses (the preset with the user's
// overrides: the default patch size is a share of the scene's extent, hence after the load).
#include "bake/output_inputs.h"
#include "bake/resolved_settings.h"
#include "bake/scene_stage.h"
#include "bake/stage.h"

namespace radbake::bake {
namespace {

StageOutcome load(BakeContext& ctx) {
  const LoadedScene& loaded = ctx.artefacts.put(run_load_stage(ctx.options.scene, ctx.options.units));
  check_output_keeps_inputs(ctx.options.out, loaded.scene);  // before anything is computed or written
  ctx.artefacts.put(resolve_settings(ctx.options, loaded.scene));
  ctx.warnings.insert(ctx.warnings.end(), loaded.warnings.begin(), loaded.warnings.end());
  return {};
}

const StageRegistration kRegistered{{.name = "load", .phase = Phase::prepare, .order = 100, .run = load}};

}  // namespace
}  // namespace radbake::bake
