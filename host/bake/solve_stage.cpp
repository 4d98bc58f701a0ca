#include "bake/solve_stage.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <utility>

#include "bake/json_keys.h"
#include "bake/hex_text.h"

namespace radbake::bake {
namespace {

TargetReport target_report(const TargetConnection& connection, const RemoteScene& scene, bool resent) {
  const protocol::HelloReply& hello = connection.hello();
  return {.spec = connection.spec(),
          .name = std::string(hello.target_name, strnlen(hello.target_name, sizeof hello.target_name)),
          .firmware = std::to_string(hello.firmware_major) + "." + std::to_string(hello.firmware_minor) + "." +
                      std::to_string(hello.firmware_patch),
          .build = hex16(hello.build_id).substr(8),
          .arena_bytes = hello.arena_bytes,
          .max_payload = hello.max_payload,
          .mode = scene.mode() == protocol::SolveMode::resident ? "resident" : "streaming",
          .form_factors_resent = resent};
}

// What the target ran inside the session's solve polling.
InstructionsReport instructions_report(const ShotInstructions& counted, int icount_shift) {
  return {static_cast<std::uint64_t>(counted.total()), counted.median(), counted.per_shot.size(), counted.ticks_per_instruction,
          "QEMU -icount shift=" + std::to_string(icount_shift) + ", SysTick"};
}

}  // namespace

TargetConnection& connect_target(std::unique_ptr<ResidentTarget>& resident, const TargetChoice& target,
                                 const std::string& identity) {
  if (!resident || resident->identity != identity) {
    resident = std::make_unique<ResidentTarget>();
    resident->identity = identity;
    resident->connection = std::make_unique<TargetConnection>(target);
  }
  return *resident->connection;
}

SolveStageResult run_solve_stage(std::unique_ptr<ResidentTarget>& resident, const SolveStageInput& in, QuantisedScene quantised) {
  connect_target(resident, in.target, in.identity);
  ResidentTarget& r = *resident;
  TargetLink& link = r.connection->link();
  const LinkStats before = link.stats();
  SolveStageResult out;
  out.form_factors_kept = r.scene && r.geometry_key == in.geometry_key && r.scene->mode() == protocol::SolveMode::resident &&
                          quantised.mantissa == r.quantised.mantissa && quantised.shift == r.quantised.shift;
  r.quantised = std::move(quantised);
  if (out.form_factors_kept) r.scene->update_materials(r.quantised);
  else r.scene = std::make_unique<RemoteScene>(link, r.quantised, in.mode);
  r.geometry_key = in.geometry_key;

  RemoteSolveOptions solve_options;
  solve_options.tolerance = in.tolerance;
  solve_options.max_shots = in.max_shots;
  solve_options.progress = [&](const protocol::StatusReply& s) {
    const double emitted = static_cast<double>(s.emitted_power), unshot = static_cast<double>(s.unshot_power);
    if (in.progress && emitted > 0 && unshot > 0)  // log progress from 1 down to the tolerance
      in.progress(std::clamp(std::log(emitted / unshot) / std::log(1 / in.tolerance), 0.0, 1.0));
  };
  FixedSolveResult solution = r.scene->solve(solve_options);
  if (in.progress) in.progress(1.0);

  out.target = target_report(*r.connection, *r.scene, !out.form_factors_kept);
  out.solve = {.shots = solution.report.shots,
               .stop = fw::stop_reason_name(solution.report.stop),
               .tolerance = in.tolerance,
               .unshot_fraction = solution.unshot_fraction,
               .lost_energy_fraction = solution.residue_fraction,
               .saturations = solution.report.saturations,
               .instructions = std::nullopt};
  out.link = link_report(before, link.stats());
  if (r.connection->counting()) {
    // Its QEMU ends to complete the counts, so the next bake starts another (also when the count fails).
    const std::unique_ptr<ResidentTarget> ended = std::move(resident);
    ended->scene.reset();
    out.solve.instructions = instructions_report(ended->connection->end_and_count(solution.report.shots),
                                                 ended->connection->icount_shift());
  }
  out.radiosity = std::move(solution.radiosity);
  return out;
}

void to_json(nlohmann::json& j, const InstructionsReport& r) {
  j = {{"total", r.total},
       {"per_shot_median", r.per_shot_median},
       {"shots_counted", r.shots_counted},
       {"ticks_per_instruction", r.ticks_per_instruction},
       {"method", r.method}};
}

void from_json(const nlohmann::json& j, InstructionsReport& r) {
  // A negative count would wrap silently in get<unsigned>: refused, naming it.
  for (const char* count : {"total", "shots_counted"})
    if (!j.at(count).is_number_unsigned())
      throw nlohmann::json::type_error::create(
          302, std::string("solve.instructions.") + count + " is " + j[count].dump() + ", not a count", nullptr);
  read_keys(j, "total", r.total, "per_shot_median", r.per_shot_median, "shots_counted", r.shots_counted, "ticks_per_instruction",
            r.ticks_per_instruction, "method", r.method);
}

void to_json(nlohmann::json& j, const SolveReport& r) {
  j = {{"shots", r.shots},
       {"stop", r.stop},
       {"tolerance", r.tolerance},
       {"unshot_fraction", r.unshot_fraction},
       {"lost_energy_fraction", r.lost_energy_fraction},
       {"saturations", r.saturations}};
  if (r.instructions) j["instructions"] = *r.instructions;
}

void from_json(const nlohmann::json& j, SolveReport& r) {
  read_keys(j, "shots", r.shots, "stop", r.stop, "tolerance", r.tolerance, "unshot_fraction", r.unshot_fraction,
            "lost_energy_fraction", r.lost_energy_fraction, "saturations", r.saturations);
  r.instructions.reset();
  if (j.contains("instructions")) r.instructions = j["instructions"].get<InstructionsReport>();
}

}  // namespace radbake::bake
