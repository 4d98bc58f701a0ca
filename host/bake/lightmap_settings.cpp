#include "bake/lightmap_settings.h"
#include "scene/number_text.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace radbake::bake {

namespace {}  // namespace

LightmapSettings resolve_lightmap_settings(const BakeOptions& o, const scene::Scene& scene, double patch_size,
                                           double texels_per_patch) {
  LightmapSettings s;
  if (o.uv != "atlas" && o.uv != "scene")
    throw std::invalid_argument("--uv " + o.uv + ": the lightmap layout is 'atlas' (generated) or 'scene' (the file's own)");
  s.uv = o.uv;
  if (o.lightmap_max_size) {
    if (*o.lightmap_max_size < kLightmapMinSize || *o.lightmap_max_size > kLightmapMaxSizeLimit)
      throw std::invalid_argument("--lightmap-max-size " + std::to_string(*o.lightmap_max_size) + ": a page side must be in [" +
                                  std::to_string(kLightmapMinSize) + ", " + std::to_string(kLightmapMaxSizeLimit) + "] texels");
    s.max_size = *o.lightmap_max_size;
  }
  if (o.texels_per_unit) {
    if (!std::isfinite(*o.texels_per_unit) || !(*o.texels_per_unit > 0))
      throw std::invalid_argument("--texels-per-unit " + scene::number_text(*o.texels_per_unit) +
                                  ": not a finite positive density");
    s.texels_per_unit = *o.texels_per_unit;
    s.texels_per_unit_source = "--texels-per-unit";
  } else {
    const double per_extent = kTexelsPerExtent / scene.extent(), per_patch = texels_per_patch / patch_size;
    s.texels_per_unit = std::max(per_extent, per_patch);
    s.texels_per_unit_source = per_extent >= per_patch
                                   ? "default: " + scene::number_text(kTexelsPerExtent) + " across the scene's extent"
                                   : "default: " + scene::number_text(texels_per_patch) + " across a patch (finer than " +
                                         scene::number_text(kTexelsPerExtent) + " across the extent)";
  }
  double area = 0;
  for (const scene::Surface& surface : scene.surfaces)
    if (!scene.materials.at(static_cast<std::size_t>(surface.material)).occluder_only()) area += surface.area;
  const double texels = area * s.texels_per_unit * s.texels_per_unit;
  if (texels > kLightmapTexelBudget)
    throw std::invalid_argument("--texels-per-unit " + scene::number_text(s.texels_per_unit) + ": the solved surfaces (" +
                                scene::number_text(area) + " square units) would take about " + scene::number_text(texels) +
                                " texels, more than " + scene::number_text(kLightmapTexelBudget) + "; at most " +
                                scene::number_text(std::sqrt(kLightmapTexelBudget / area)) + " texels per unit fit");
  return s;
}

}  // namespace radbake::bake
