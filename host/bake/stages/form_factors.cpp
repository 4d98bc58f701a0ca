// The form factors (from the cache when the geometry and method are the last bake's: a material
// change keeps them) and the cull: patches that see nothing, and so are seen by nothing, leave the
// solve with B = E. In a two-level solve the element_rows stage ran first, and the patch matrix is
// the area mean of its rows (bake/stages/element_rows.cpp): no patch-level pair is computed.
#include <stdexcept>

#include "bake/element_stage.h"
#include "bake/form_factor_stage.h"
#include "bake/resolved_settings.h"
#include "bake/scene_stage.h"
#include "bake/stage.h"

namespace radbake::bake {
namespace {

StageOutcome form_factors(BakeContext& ctx) {
  const BakeOptions& o = ctx.options;
  const ResolvedSettings& settings = ctx.artefacts.get<ResolvedSettings>();
  const MeshedScene& meshed = ctx.artefacts.get<MeshedScene>();
  const FormFactorStageOptions ff_options{.method = settings.form_factors,
                                          .use_cache = o.use_cache,
                                          .cache_dir = o.cache_dir,
                                          .progress = ctx.progress("form factors")};
  const ElementRowsResult* rows = ctx.artefacts.has<ElementRowsResult>() ? &ctx.artefacts.get<ElementRowsResult>() : nullptr;
  const ElementedScene* elements = rows ? &ctx.artefacts.get<ElementedScene>() : nullptr;
  const FormFactorStageResult& ff = ctx.artefacts.put(
      rows ? given_form_factor_stage(formfactor::patch_matrix_from_rows(rows->rows, elements->polygons.patches,
                                                                        elements->elements.parent, meshed.form_factor_scene),
                                     !o.use_cache      ? CacheOutcome::off
                                     : rows->cache_hit ? CacheOutcome::hit
                                                       : CacheOutcome::miss,
                                     meshed.mesh, meshed.form_factor_scene, ff_options)
           : run_form_factor_stage(meshed.mesh, meshed.form_factor_scene, ff_options));
  if (!ff.not_cached.empty()) ctx.warnings.push_back("form factors not cached: " + ff.not_cached);
  BakeReport& report = ctx.report;
  report.form_factors = form_factor_report(ff, settings.form_factors);
  report.scene.patches_solved = ff.cull->kept.size();
  report.scene.culled = cull_report(*ff.cull, ctx.artefacts.get<LoadedScene>().scene);
  for (const CulledSurfaceReport& c : report.scene.culled->by_surface)
    report.surfaces.at(static_cast<std::size_t>(c.surface)).culled = static_cast<std::size_t>(c.patches);
  if (ff.cull->kept.empty()) throw std::invalid_argument(o.scene.string() + ": no patch sees another: nothing to solve");
  const bool hit = ff.cache == CacheOutcome::hit;
  if (rows) return {.ran = !hit, .note = std::string("the area mean of the ") + (hit ? "cached " : "") + "element rows"};
  return {.ran = !hit, .note = hit ? "from the form-factor cache" : ""};
}

// The same geometry, so the same surfaces: the culled counts are the reused cull's.
std::optional<std::string> reuse(BakeReport& report, const nlohmann::json& previous) {
  previous.at("form_factors").get_to(report.form_factors);
  report.scene.patches_solved = previous.at("scene").value("patches_solved", report.scene.patches);
  const auto last = previous.at("surfaces").get<std::vector<SurfaceReport>>();
  if (last.size() != report.surfaces.size()) return std::nullopt;
  for (std::size_t i = 0; i < last.size(); ++i) report.surfaces[i].culled = last[i].culled;
  return "reused: same geometry and method as the last bake in this folder";
}

const StageRegistration kRegistered{
    {.name = "form_factors", .phase = Phase::solve, .order = 200, .run = form_factors, .reuse = reuse}};

}  // namespace
}  // namespace radbake::bake
