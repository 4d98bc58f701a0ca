// The stage rule (DESIGN.md; bake/bake_state.h): what a re-bake into a folder must run again, from
// the keys of what it was given and the state the folder's last bake left.
//   - geometry key (the form-factor cache key: patches, occluders, method and its parameters)
//     changed → everything runs;
//   - solve key (the geometry key, every patch's reflectance and emission — a texture's texels set a
//     textured patch's —, bits, tolerance, shot limit, target) changed →
//     quantise, solve and display run, the form factors come from the cache;
//   - neither → only the display runs, from the radiosity the folder kept.
// The solve key is the Baker's, from the solve stages' own contributions (bake/stage.h, Stage::key):
// a new stage whose output depends on more inputs adds them there, in its own file.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "bake/bake_options.h"
#include "bake/bake_state.h"

namespace radbake::bake {

// The target as the solve key sees it. A counted and an uncounted bake solve alike, but their
// reports differ: not the same solve to reuse.
std::string target_identity(const BakeOptions& options);

// True when the folder's last bake solved exactly this (same geometry key, patch count and solve
// key): its radiosity and its form-factor, target, solve and link reports are reused and only the
// display runs. Otherwise form factors (from the cache when only materials changed), quantise and
// solve run.
bool solve_reusable(const std::optional<BakeState>& previous, std::uint64_t geometry_key, std::uint64_t solve_key,
                    std::size_t patch_count);

}  // namespace radbake::bake
