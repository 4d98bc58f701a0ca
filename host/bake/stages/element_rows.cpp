// The form factors of a two-level solve (bake/element_stage.h): every element's row to the patches
// (from the cache when the geometry is the last bake's), and from them the patch matrix the solve
// uses, F_ps = Σ_{e∈p} A_e F_es / A_p, so that the patch solve and the final gather see the same
// transfers (a patch's elements then average to the patch). It replaces the form-factor stage's
// patch matrix; that stage's cull (patches that see nothing) stands.
#include "bake/element_stage.h"
#include "bake/form_factor_stage.h"
#include "bake/resolved_settings.h"
#include "bake/scene_stage.h"
#include "bake/stage.h"
#include "bake/stage_log.h"

namespace radbake::bake {
namespace {

StageOutcome element_rows_stage(BakeContext& ctx) {
  if (!ctx.artefacts.has<ElementedScene>())
    return {.ran = false, .note = std::string(kStageOffNote) + "the patches are the elements"};
  const BakeOptions& o = ctx.options;
  const MeshedScene& meshed = ctx.artefacts.get<MeshedScene>();
  const ElementedScene& elements = ctx.artefacts.get<ElementedScene>();
  FormFactorStageResult& ff = ctx.artefacts.get_mutable<FormFactorStageResult>();
  const ElementRowsResult& rows = ctx.artefacts.put(
      element_rows(meshed.form_factor_scene, elements, ctx.artefacts.get<ResolvedSettings>().form_factors,
                   element_rows_key(ff.key, elements.elements.per_side), o.use_cache, o.cache_dir, ctx.progress("element rows")));
  if (!rows.not_cached.empty()) ctx.warnings.push_back("element rows not cached: " + rows.not_cached);
  ff.matrix = formfactor::patch_matrix_from_rows(rows.rows, elements.polygons.patches, elements.elements.parent,
                                                 meshed.form_factor_scene);
  return {.ran = !rows.cache_hit, .note = rows.cache_hit ? "from the cache" : ""};
}

// Its report part is the gather stage's ("elements").
// Off in a folder baked without elements (the same solve key means the same setting now).
std::optional<std::string> reuse(BakeReport&, const nlohmann::json& previous) {
  if (!previous.contains("elements")) return std::string(kStageOffNote) + "the patches are the elements";
  return "reused with the solve";
}

const StageRegistration kRegistered{
    {.name = "element_rows", .phase = Phase::solve, .order = 250, .run = element_rows_stage, .reuse = reuse}};

}  // namespace
}  // namespace radbake::bake
