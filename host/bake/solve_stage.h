// The solve stage: the quantised scene sent to the target and solved there. The target is kept
// between bakes (ResidentTarget, which the Baker owns): a material change on a resident target then
// sends the new reflectance and emission only, not the form factors again.
//
// Its report parts are report.json's "target", "solve" and "link" (bake/link_report.h).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bake/link_report.h"
#include "bake/target_connection.h"
#include "fixed/quantise.h"
#include "target/remote_solve.h"

namespace radbake::bake {

// The target between bakes, and the scene it holds (for a material-only re-bake).
struct ResidentTarget {
  std::string identity;  // bake/stage_rule.h's target_identity: another one connects afresh
  std::unique_ptr<TargetConnection> connection;
  std::uint64_t geometry_key = 0;
  QuantisedScene quantised;  // what `scene` sends from: it must outlive it
  std::unique_ptr<RemoteScene> scene;
};

struct SolveStageInput {
  TargetChoice target;
  std::string identity;  // target_identity(options)
  TargetMode mode = TargetMode::automatic;
  std::uint64_t geometry_key = 0;
  double tolerance = 0;
  std::uint32_t max_shots = 0;
  std::function<void(double fraction)> progress;  // from 1 down to the tolerance, logarithmically
};

struct TargetReport {
  std::string spec, name, firmware, build;  // build: the last 8 hex digits of the build id
  std::uint32_t arena_bytes = 0;
  std::uint16_t max_payload = 0;
  std::string mode;  // "resident" or "streaming"
  bool form_factors_resent = true;
};
// Its fields are report.json's keys: one list for writing and reading back.
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(TargetReport, spec, name, firmware, build, arena_bytes, max_payload, mode, form_factors_resent)

struct InstructionsReport {
  std::uint64_t total = 0;  // unsigned, as a count is (and as report.json's reader reads it back)
  double per_shot_median = 0;
  std::size_t shots_counted = 0;
  double ticks_per_instruction = 0;
  std::string method;
};
// By hand: reading back refuses a count that is not a whole number >= 0 (a negative one would
// wrap), naming it; the bench reads its points' counts this way.
void to_json(nlohmann::json& j, const InstructionsReport& r);
void from_json(const nlohmann::json& j, InstructionsReport& r);  // throws nlohmann::json::exception

struct SolveReport {
  std::uint32_t shots = 0;
  std::string stop;
  double tolerance = 0;
  double unshot_fraction = 0, lost_energy_fraction = 0;
  std::uint32_t saturations = 0;
  std::optional<InstructionsReport> instructions;  // a counting (qemu:) target only
};
// By hand: "instructions" is written only when there are some.
void to_json(nlohmann::json& j, const SolveReport& r);
void from_json(const nlohmann::json& j, SolveReport& r);  // throws nlohmann::json::exception

struct SolveStageResult {
  std::vector<double> radiosity;   // [solved index · channels + channel], the scene's units
  bool form_factors_kept = false;  // a material change on a resident target: PATCHES only
  TargetReport target;
  SolveReport solve;
  LinkReport link;
};

// The target `resident` holds when it is `identity`'s, else a new connection (its handshake done):
// how a bake learns the target's capacity before the form factors. Throws what TargetConnection throws.
TargetConnection& connect_target(std::unique_ptr<ResidentTarget>& resident, const TargetChoice& target,
                                 const std::string& identity);

// Connects (connect_target) when `resident` holds no target or another one; a counting target is ended after the
// solve (to complete its counts) and `resident` is left empty. Throws what the connection and the
// remote solve throw (TransportError, std::runtime_error).
SolveStageResult run_solve_stage(std::unique_ptr<ResidentTarget>& resident, const SolveStageInput& input,
                                 QuantisedScene quantised);

}  // namespace radbake::bake
