// The bake's presets: each names one trade between time and accuracy. Flags override any part.
// Chosen from the error/time front `radbake bench` measures on the shipped Cornell box
// (docs/bench/cornell-box.md; quality.cpp says what each figure bought).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "formfactor/method.h"

namespace radbake::bake {

enum class Quality { draft, normal, high };

// Throws std::invalid_argument naming the value and the choices.
Quality parse_quality(std::string_view text);
const char* to_string(Quality quality);

struct BakeSettings {
  double patches_per_scale = 16;  // patch size = Scene::mesh_scale() / this
  FormFactorMethod form_factors;
  int form_factor_bits = 16;
  double tolerance = 1e-4;  // unshot fraction of the emitted power at which the solve stops
  std::uint32_t max_shots = 2'000'000;
  double lightmap_texels_per_patch = 4;  // across one patch edge
};

BakeSettings preset(Quality quality);

}  // namespace radbake::bake
