// A bake is a list of stages, each defined and registered in its own file (bake/stages/*.cpp) and
// run by the Baker in the order of its phase and place. A stage reads the results of earlier
// stages by type from the context's artefacts, adds its own, and writes its part of the report; so
// adding a stage is adding one file to bake/stages/ (host/bake/README.md: how).
//
// The phases are the stage rule (DESIGN.md):
//   - prepare: every bake, before the rule decides; what a re-bake compares with the last (the
//     scene, its mesh, the geometry key);
//   - solve: unless the folder's last bake solved the same (same geometry key and solve key; every
//     solve stage adds what its output depends on to the solve key); a geometry change reaches
//     the form factors through their cache key, a material change keeps them;
//   - display: every bake, from the solve's radiosity or the one the folder kept.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include "bake/artefacts.h"
#include "bake/bake_options.h"
#include "bake/bake_report.h"
#include "io/fnv1a.h"

namespace radbake::bake {

struct ResidentTarget;

enum class Phase { prepare, solve, display };

// What every bake's stages share besides their artefacts.
struct BakeContext {
  const BakeOptions& options;
  BakeReport& report;
  std::vector<std::string>& warnings;         // report.json's and the CLI's, in order
  std::unique_ptr<ResidentTarget>& resident;  // the target a Baker keeps between bakes
  std::filesystem::path out;                  // the staging folder (set before the solve phase)
  Artefacts artefacts;

  // For a long stage's progress: reports `fraction` of `stage` when asked, and ends the stage at
  // once when a stop signal came (from any worker thread: io/interruption.h).
  std::function<void(double fraction)> progress(const char* stage) const;
};

// The spine of every bake, which the Baker itself reads: the mesh stage's geometry key (the form
// factors' cache key) and the per-patch radiosity the solve phase (or the folder's state) leaves.
struct GeometryKey {
  std::uint64_t value = 0;
  std::size_t patches = 0;  // in the mesh: radiosity kept by the folder must have as many
};
struct PatchRadiosity {
  std::vector<glm::dvec3> rgb;  // per mesh patch
};

struct StageOutcome {
  bool ran = true;   // false: its result came from elsewhere (a cache), logged as not run
  std::string note;  // report.json's stages[].note; empty: none
};

struct Stage {
  std::string_view name = {};  // report.json's stages[].stage and the bench's seconds column
  Phase phase = Phase::prepare;
  int order = 0;  // within its phase, ascending (the built-in stages leave gaps of 100)
  StageOutcome (*run)(BakeContext&) = nullptr;
  // Solve phase only: adds to the solve key what this stage's output depends on besides earlier
  // stages' results (a material, a bit count, the target), so that a change re-solves.
  void (*key)(const BakeContext&, Fnv1a&) = nullptr;
  // Solve phase only: when the solve is reused, takes this stage's report part from the folder's
  // last report.json and returns the log's note; nullopt when that report lacks it (an older
  // radbake's), and then the whole solve phase runs again. Unset: the stage's `section` is copied.
  std::optional<std::string> (*reuse)(BakeReport& report, const nlohmann::json& previous) = nullptr;
  // report.json's key of a report part the stage writes through report.sections (a stage added
  // after the built-in ones, whose parts are BakeReport's fields); empty: none.
  std::string_view section = {};
};

// Every registered stage, by phase then order; checked (check_stages) on first use.
const std::vector<Stage>& registered_stages();
// Throws std::logic_error naming the stage for a registration mistake: two stages with one name, one
// place or one section, a stage without a name or a run, a section that is one of report.json's
// own keys, a key or reuse outside the solve phase. The first bake finds one, and so do the tests.
void check_stages(const std::vector<Stage>& stages);
std::vector<const Stage*> stages_of(Phase phase);

// At namespace scope in a stage's file: `const StageRegistration kRegistered{{.name = ..., ...}};`
struct StageRegistration {
  explicit StageRegistration(const Stage& stage);
};

}  // namespace radbake::bake
