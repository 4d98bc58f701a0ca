// The solve on the target (the resident target a Baker keeps is reused: a material change then
// sends reflectance and emission only), and every mesh patch's radiosity from it.
#include "bake/form_factor_stage.h"
#include "bake/quantise_stage.h"
#include "bake/resolved_settings.h"
#include "bake/scene_stage.h"
#include "bake/solve_problem.h"
#include "bake/solve_stage.h"
#include "bake/stage.h"
#include "bake/stage_rule.h"

namespace radbake::bake {
namespace {

StageOutcome solve(BakeContext& ctx) {
  const BakeOptions& o = ctx.options;
  const ResolvedSettings& settings = ctx.artefacts.get<ResolvedSettings>();
  QuantiseStageResult& q = ctx.artefacts.get_mutable<QuantiseStageResult>();
  const SolveStageResult s = run_solve_stage(ctx.resident,
                                             {.target = {o.target, o.emulator_args, o.count_instructions, o.window},
                                              .identity = target_identity(o),
                                              .mode = o.mode,
                                              .geometry_key = ctx.artefacts.get<GeometryKey>().value,
                                              .tolerance = settings.tolerance,
                                              .max_shots = settings.max_shots,
                                              .progress = ctx.progress("solve")},
                                             std::move(q.quantised));
  ctx.report.target = s.target;
  ctx.report.solve = s.solve;
  ctx.report.link = s.link;
  ctx.artefacts.put(
      PatchRadiosity{patch_radiosity(ctx.artefacts.get<LoadedScene>().scene, ctx.artefacts.get<MeshedScene>().mesh,
                                     ctx.artefacts.get<FormFactorStageResult>().cull->kept, q.channel_count, s.radiosity)});
  return {.note = s.form_factors_kept ? "materials only: form factors kept on the target" : ""};
}

void key(const BakeContext& ctx, Fnv1a& h) {
  const ResolvedSettings& s = ctx.artefacts.get<ResolvedSettings>();
  h.value(s.tolerance);
  h.value(s.max_shots);
  h.text(target_identity(ctx.options));
}

std::optional<std::string> reuse(BakeReport& report, const nlohmann::json& previous) {
  previous.at("target").get_to(report.target);
  previous.at("solve").get_to(report.solve);
  previous.at("link").get_to(report.link);
  return "reused: same materials, bits, tolerance and target as the last bake";
}

const StageRegistration kRegistered{
    {.name = "solve", .phase = Phase::solve, .order = 400, .run = solve, .key = key, .reuse = reuse}};

}  // namespace
}  // namespace radbake::bake
