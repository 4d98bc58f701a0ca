// The preset with the user's overrides, checked: the numbers every stage of a bake uses.
#pragma once

#include <cstdint>

#include "bake/bake_options.h"
#include "bake/lightmap_settings.h"
#include "formfactor/method.h"
#include "scene/mesher.h"
#include "scene/scene.h"

namespace radbake::bake {

struct ResolvedSettings {
  double patch_size = 0;                            // scene units
  double contact_grading = scene::kContactGrading;  // the row beside a standing contact, in patch sizes
  FormFactorMethod form_factors;
  int form_factor_bits = 16;
  double tolerance = 0;
  std::uint32_t max_shots = 0;
  double lightmap_texels_per_patch = 4;
  LightmapSettings lightmap;
};

// The patch size defaults to a share of the scene's extent, hence the scene. Throws
// std::invalid_argument for a patch size, tolerance or bit count out of range.
ResolvedSettings resolve_settings(const BakeOptions& options, const scene::Scene& scene);

}  // namespace radbake::bake
