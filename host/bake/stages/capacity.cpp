// Whether the target can hold the meshed scene, from the mesh and the handshake, before the form
// factors (the longest stage): a scene too large is refused in moments, saying what would fit. The
// connection it opens is the one the solve then uses.
#include "bake/capacity_check.h"
#include "bake/scene_stage.h"
#include "bake/solve_stage.h"
#include "bake/stage.h"
#include "bake/stage_rule.h"

namespace radbake::bake {
namespace {

StageOutcome capacity(BakeContext& ctx) {
  const BakeOptions& o = ctx.options;
  const TargetChoice target{o.target, o.emulator_args, o.count_instructions, o.window};
  const TargetConnection& connection = connect_target(ctx.resident, target, target_identity(o));
  check_capacity(connection.hello(), ctx.artefacts.get<LoadedScene>().scene, ctx.artefacts.get<MeshedScene>().mesh, o.mode);
  return {};
}

// The target's identity is in the solve key (the solve stage's): a reused solve asks nothing of it.
std::optional<std::string> reuse(BakeReport&, const nlohmann::json&) { return "not needed: the solve is reused"; }

const StageRegistration kRegistered{{.name = "capacity", .phase = Phase::solve, .order = 100, .run = capacity, .reuse = reuse}};

}  // namespace
}  // namespace radbake::bake
