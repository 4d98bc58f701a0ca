// The system the target solves: the solved patches' materials and their form factors in fixed
// point, rows above 1 scaled to 1 first (README "Reflectance ceiling and rows above 1").
#include "bake/form_factor_stage.h"
#include "bake/quantise_stage.h"
#include "bake/resolved_settings.h"
#include "bake/scene_stage.h"
#include "bake/solve_problem.h"
#include "bake/stage.h"

namespace radbake::bake {
namespace {

StageOutcome quantise(BakeContext& ctx) {
  const FormFactorStageResult& ff = ctx.artefacts.get<FormFactorStageResult>();
  const QuantiseStageResult& q = ctx.artefacts.put(
      run_quantise_stage({.scene = ctx.artefacts.get<LoadedScene>().scene,
                          .mesh = ctx.artefacts.get<MeshedScene>().mesh,
                          .form_factors = ff.matrix,
                          .solved = ff.cull->kept,
                          .form_factor_bits = ctx.artefacts.get<ResolvedSettings>().form_factor_bits,
                          .method_key = ff.method_key,
                          .stats = ff.stats}));
  ctx.report.quantisation = q.report;
  ctx.report.normalisation = q.normalisation;
  if (!q.normalisation.warning.empty()) ctx.warnings.push_back(q.normalisation.warning);
  return {};
}

// The materials of every patch and the bits: what the quantised system holds besides the form factors.
void key(const BakeContext& ctx, Fnv1a& h) {
  const scene::Scene& scene = ctx.artefacts.get<LoadedScene>().scene;
  for (const scene::Patch& p : ctx.artefacts.get<MeshedScene>().mesh.patches) {
    h.value(patch_reflectance(scene, p));
    h.value(patch_emission(scene, p));
  }
  h.value(ctx.artefacts.get<ResolvedSettings>().form_factor_bits);
}

std::optional<std::string> reuse(BakeReport& report, const nlohmann::json& previous) {
  const nlohmann::json& ff = previous.at("form_factors");
  ff.at("quantisation").get_to(report.quantisation);
  ff.at("normalisation").get_to(report.normalisation);
  return "reused with the solve";
}

const StageRegistration kRegistered{
    {.name = "quantise", .phase = Phase::solve, .order = 300, .run = quantise, .key = key, .reuse = reuse}};

}  // namespace
}  // namespace radbake::bake
