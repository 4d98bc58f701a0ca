// The lightmap's resolution and layout, the user's choice (--texels-per-unit, --lightmap-max-size,
// --uv). Display only: none of them is in the solve key (bake/stage_rule.h), so a re-bake that
// changes only these re-runs the display stage from the radiosity the folder kept.
//
// The default density: 256 texels across the scene's extent, and never fewer than the preset's
// texels per patch edge (4) over the patch size. In texels per unit of the file, so it scales
// with the scene whatever its units: a 7 m room gets 256 / 7 ≈ 37 texels per metre (Unity's
// default is 40), tinyobjloader's Cornell box in millimetres (extent 559) 0.46 per millimetre.
#pragma once

#include <string>

#include "bake/bake_options.h"
#include "scene/scene.h"

namespace radbake::bake {

inline constexpr double kTexelsPerExtent = 256;
inline constexpr int kDefaultLightmapMaxSize = 4096;  // a page side every engine loads; Godot's limit is 16384
inline constexpr int kLightmapMaxSizeLimit = 16384;
inline constexpr int kLightmapMinSize = 16;
// About 2^26 texels in all (768 MiB of linear float RGB while baking): past it a density is refused.
inline constexpr double kLightmapTexelBudget = 67'108'864;

struct LightmapSettings {
  double texels_per_unit = 0;  // > 0 once resolved; 0: 4 / patch size (for callers without a scene)
  std::string texels_per_unit_source;
  int max_size = kDefaultLightmapMaxSize;
  std::string uv = "atlas";  // "atlas" (generated) or "scene" (the file's own: glTF TEXCOORD_1, OBJ vt)
};

// Throws std::invalid_argument naming the flag and the value: texels per unit not finite and
// positive or making more than the texel budget over the solved surfaces' area, a max size outside
// [16, 16384], a layout other than atlas or scene.
LightmapSettings resolve_lightmap_settings(const BakeOptions& options, const scene::Scene& scene, double patch_size,
                                           double texels_per_patch);

}  // namespace radbake::bake
