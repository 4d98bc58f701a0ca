// `radbake bake` as a library: scene → patches → form factors → quantised → solved on a target →
// patches.csv, lightmaps, view.png, scene.glb and report.json in one output folder. Each stage is a
// function of its own (bake/*_stage.h) with its part of the report; the Baker runs them in order
// and applies the stage rule.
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
#include <memory>
#include <string>
#include <vector>

#include "bake/bake_options.h"
#include "bake/bake_report.h"

namespace radbake::bake {

struct BakeResult {
  BakeReport report;  // report.to_json() is what report.json holds
  std::vector<std::string> warnings;
  std::filesystem::path out;
};

struct ResidentTarget;

class Baker {
 public:
  Baker();
  ~Baker();
  // Throws std::invalid_argument for bad options, scene::SceneError for a bad scene file,
  // std::runtime_error (and its kinds) for a target or output that fails; DIR is then untouched.
  BakeResult bake(const BakeOptions& options);

 private:
  std::unique_ptr<ResidentTarget> resident_;  // the target and what it holds, between bakes
};

}  // namespace radbake::bake
