// A lightmap in the layout the file brings (scene/lightmap_uvs.h), for `--uv scene`: one square
// page whose texels are the file's UV triangles rasterised, each covered texel the point of the
// scene under its centre and the patch that holds that point.
//
// Refused (std::invalid_argument, named): a scene without such UVs; a UV outside [0, 1] (which
// triangle, which value); a solved surface with patches no UV triangle lies on (which surface);
// UV triangles that overlap on more than kMaxUvOverlap of the texels they cover (a lightmap texel
// can hold one place's light). Overlap is measured at the page's own resolution: texel centres
// strictly inside two or more triangles.
//
// The page's side: the file's UVs at texels_per_unit on average, side = texels_per_unit ×
// √(scene area of the UV triangles / their area in UV), at least 16 and at most max_size.
#pragma once

#include <cstddef>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "image/image.h"
#include "lightmap/bake.h"
#include "scene/mesher.h"
#include "scene/scene.h"

namespace radbake::lightmap {

inline constexpr double kMaxUvOverlap = 0.01;

struct SceneUvLayout {
  int size = 0;                         // the page is size × size texels
  double texels_per_unit = 0.0;         // as used: lower than asked when max_size capped the side
  std::vector<glm::dvec2> vertex_uv;    // [mesh vertex] → the UV of the file's triangle under it ((0, 0) for occluders)
  std::vector<int> texel_patch;         // [y · size + x] → the patch under the texel centre, -1 if none
  std::vector<glm::dvec3> texel_point;  // [y · size + x] → the scene point under it, where texel_patch ≥ 0
  std::vector<int> texel_source;        // [y · size + x] → the covered texel it repeats (itself when covered), -1 if none
  std::size_t claimed_texels = 0;       // texel centres inside some UV triangle
  std::size_t overlapped_texels = 0;    // of those, centres strictly inside two or more
  double overlap_fraction = 0.0;        // overlapped / claimed
  int patches_without_texel = 0;        // solved patches no texel centre falls on
  int patches_across_seam = 0;          // patches whose vertices' UVs disagree with the UV at their centroid by > 1 texel
};

// Throws std::invalid_argument as above, or for texels_per_unit not finite and positive or
// max_size < 16.
SceneUvLayout build_scene_uv_layout(const scene::Scene& scene, const scene::PatchMesh& mesh, double texels_per_unit,
                                    int max_size);

// The page: each covered texel the value at its scene point (smooth: interpolated in its patch
// from per-vertex values; flat: the patch's), every other texel its nearest covered texel's.
image::LinearImage bake_scene_uv_lightmap(const SceneUvLayout& layout, const scene::PatchMesh& mesh, const LightmapValues& values,
                                          Shading shading = Shading::smooth);

}  // namespace radbake::lightmap
