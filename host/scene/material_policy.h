// What a file's material values may become: reflectance in [0, max_reflectance] (a textured
// material's factor only ≥ 0: the ceiling applies to factor × texels, per patch), emission ≥ 0.
// Values that are not numbers are refused; out-of-range ones are clamped and reported, naming the
// material and where it is defined. Internal to radbake_scene.
#pragma once

#include <vector>

#include "scene/raw_scene.h"

namespace radbake::scene {

// `used[m]`: some face uses material m (an unused material is still clamped, and said to be unused).
void apply_material_policy(std::vector<RawMaterial>& materials, const std::vector<bool>& used, double max_reflectance,
                           Diagnostics& out);

}  // namespace radbake::scene
