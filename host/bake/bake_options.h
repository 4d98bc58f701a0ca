// What `radbake bake` is asked to do: the scene, the folder, the target and the preset with its
// overrides. Every stage reads its part of this; bake/bake_settings.h turns the preset and the
// overrides into the numbers the stages use.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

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
  // The most streaming COLUMN requests in flight (the board may allow fewer); the solve does not
  // depend on it, so it is no part of any stage's identity.
  std::uint8_t window = protocol::kMaxWindow;
  Quality quality = Quality::normal;
  // Overrides of the preset; unset means the preset's value.
  std::optional<double> patch_size;       // scene units
  std::optional<double> contact_grading;  // patch sizes (scene::MeshOptions::contact_grading); default its default
  std::optional<double> tolerance;
  std::optional<std::uint32_t> max_shots;
  std::optional<std::string> ff_method;
  std::optional<int> ff_samples, ff_resolution, ff_bits;
  std::optional<std::string> camera;  // "eye,target,up,fov"
  // Receiving elements per patch side (bake/element_stage.h): the patches shoot, per_side² elements
  // each receive and are displayed. 1: off, the patches are the elements.
  int elements = 1;
  // The lightmap (bake/lightmap_settings.h; display only): texels per scene unit, the largest
  // page side, and the layout ("atlas" or "scene").
  std::optional<double> texels_per_unit;
  std::optional<int> lightmap_max_size;
  std::string uv = "atlas";
  std::string units;                // --units; empty: the file's or a guess
  std::filesystem::path cache_dir;  // empty: FormFactorCache::default_directory()
  bool use_cache = true;
  int threads = 0;
  // Called with a stage's name and the fraction done; never from two threads at once.
  std::function<void(const std::string& stage, double fraction)> progress;
};

}  // namespace radbake::bake
