// `radbake bake` as a library: scene → patches → form factors → quantised → solved on a target →
// patches.csv, lightmaps, view.png, scene.glb and report.json in one output folder.
//
// The stage rule (DESIGN.md): a re-bake into the same folder compares what it was given with what
// the folder's last bake used (bake/bake_state.h) and runs only what changed: the view only → the
// display stage; materials → solve and display, with the form factors from the cache; geometry →
// everything. A Baker kept alive between bakes also keeps its target: a material change on a
// resident target then sends reflectance and emission only, not the form factors again.
//
// The folder is replaced as a whole (io/staged_directory.h): a failed or interrupted bake leaves the
// earlier result as it was.
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bake/quality.h"
#include "target/remote_solve.h"

namespace radbake::bake {

struct BakeOptions {
  std::filesystem::path scene;
  std::filesystem::path out;
  std::string target = "emulator";
  std::vector<std::string> emulator_args;  // e.g. {"--profile", "16k"}
  TargetMode mode = TargetMode::automatic;
  // Count the target's instructions in the solve into report["solve"]["instructions"]; a qemu:
  // target only (bake/target_connection.h). Its QEMU ends after the solve to complete the counts,
  // so a kept Baker does not keep a counting target for the next bake.
  bool count_instructions = false;
  Quality quality = Quality::normal;
  // Overrides of the preset; unset means the preset's value.
  std::optional<double> patch_size;  // scene units
  std::optional<double> tolerance;
  std::optional<std::uint32_t> max_shots;
  std::optional<std::string> ff_method;
  std::optional<int> ff_samples, ff_resolution, ff_bits;
  std::optional<std::string> camera;  // "eye,target,up,fov"
  std::string units;                  // --units; empty: the file's or a guess
  std::filesystem::path cache_dir;    // empty: FormFactorCache::default_directory()
  bool use_cache = true;
  int threads = 0;
  // Called with a stage's name and the fraction done; never from two threads at once.
  std::function<void(const std::string& stage, double fraction)> progress;
};

struct BakeResult {
  nlohmann::json report;  // what report.json holds
  std::vector<std::string> warnings;
  std::filesystem::path out;
};

class TargetConnection;

class Baker {
 public:
  Baker();
  ~Baker();
  // Throws std::invalid_argument for bad options, scene::SceneError for a bad scene file,
  // std::runtime_error (and its kinds) for a target or output that fails; DIR is then untouched.
  BakeResult bake(const BakeOptions& options);

 private:
  struct Resident;  // the target and what it holds, between bakes
  std::unique_ptr<Resident> resident_;
};

}  // namespace radbake::bake
