#include "bake/baker.h"

#include <chrono>
#include <stdexcept>

#include "bake/bake_state.h"
#include "bake/solve_stage.h"
#include "bake/stage.h"
#include "bake/stage_rule.h"
#include "io/atomic_file.h"
#include "io/interruption.h"
#include "io/staged_directory.h"

namespace radbake::bake {
namespace {

using Clock = std::chrono::steady_clock;

void run_stage(BakeContext& ctx, const Stage& stage) {
  throw_if_interrupted();
  const auto start = Clock::now();
  StageOutcome outcome = stage.run(ctx);
  ctx.report.stages.add(std::string(stage.name), outcome.ran, std::chrono::duration<double>(Clock::now() - start).count(),
                        std::move(outcome.note));
}

void run_phase(BakeContext& ctx, Phase phase) {
  for (const Stage* stage : stages_of(phase)) run_stage(ctx, *stage);
}

// The geometry key with what every solve stage's output depends on besides it.
std::uint64_t solve_key(const BakeContext& ctx) {
  Fnv1a h;
  h.value(ctx.artefacts.get<GeometryKey>().value);
  for (const Stage* stage : stages_of(Phase::solve)) {
    h.text(stage->name);
    if (stage->key) stage->key(ctx, h);
  }
  return h.h;
}

// Every solve stage's report part from the folder's last report.json, each stage logged as not run;
// false (and the report untouched) when one of them is missing there (an older radbake's report).
bool reuse_solve(BakeContext& ctx, const nlohmann::json& previous) {
  BakeReport reused = ctx.report;
  try {
    for (const Stage* stage : stages_of(Phase::solve)) {
      std::optional<std::string> note = "reused with the solve";
      if (stage->reuse) note = stage->reuse(reused, previous);
      else if (!stage->section.empty()) reused.sections.by_key[std::string(stage->section)] = previous.at(stage->section);
      if (!note) return false;
      reused.stages.add(std::string(stage->name), false, 0, std::move(*note));
    }
  } catch (const nlohmann::json::exception&) {
    return false;
  }
  ctx.report = std::move(reused);
  return true;
}

}  // namespace

Baker::Baker() = default;
Baker::~Baker() = default;

BakeResult Baker::bake(const BakeOptions& o) {
  // A target that cannot do what is asked fails before the expensive stages.
  check_target_choice({o.target, o.emulator_args, o.count_instructions, o.window});
  BakeResult result;
  BakeContext ctx{o, result.report, result.warnings, resident_, {}, {}};
  result.report.quality = to_string(o.quality);
  run_phase(ctx, Phase::prepare);
  throw_if_interrupted();

  // The output folder next: an unwritable one fails before the expensive stages.
  StagedDirectory out(o.out);
  result.out = out.target();
  ctx.out = out.path();
  if (out.reclaimed())
    result.warnings.push_back("removed " + std::to_string(out.reclaimed()) + " staging folder" +
                              (out.reclaimed() == 1 ? "" : "s") + " left beside " + out.target().string() + " by stopped bakes");

  // The stage rule: the solve phase runs unless the folder's last bake solved exactly this.
  const GeometryKey& geometry = ctx.artefacts.get<GeometryKey>();
  const std::uint64_t this_solve_key = solve_key(ctx);
  const std::optional<BakeState> previous = read_bake_state(out.target());
  if (solve_reusable(previous, geometry.value, this_solve_key, geometry.patches) && reuse_solve(ctx, previous->report))
    ctx.artefacts.put(PatchRadiosity{previous->radiosity});
  else run_phase(ctx, Phase::solve);
  run_phase(ctx, Phase::display);

  const nlohmann::json report_json = result.report.to_json();
  write_file_atomically(out.path() / "report.json", [&](std::ostream& s) { s << report_json.dump(2) << '\n'; });
  write_bake_state(out.path(), {geometry.value, this_solve_key, ctx.artefacts.get<PatchRadiosity>().rgb, report_json});
  throw_if_interrupted();  // a stop asked for before this point leaves the folder as it was
  out.commit();
  return result;
}

}  // namespace radbake::bake
