// The baked scene as one binary glTF 2.0 file (scene.glb) that ordinary viewers show as baked.
//
// What is in it:
// - One mesh of two primitives: the patches, and (if any) the occluders. Vertices are the mesh's
//   positions as they are (scene units, float); the node scales them by metres_per_unit, since
//   glTF is in metres. Triangles are render/view_triangles.h's: quads split along 0–2, occluder
//   faces ear-clipped.
// - NORMAL: per vertex, the area-weighted mean of its triangles' normals (one plane per surface,
//   so a planar surface's own normal).
// - COLOR_0 (float RGB, linear): the vertex radiosity through the lightmap's tone map, before sRGB
//   encoding (image::apply_tone_curve of exposure × radiosity), so a viewer that shows vertex colours
//   sees what the PNG shows; glTF requires colours in [0, 1], which the curve ensures.
// - _RADIOSITY (float RGB, an application attribute): the vertex radiosity itself, linear, in the
//   scene's units, unclamped, for engines that light with it. Occluder vertices carry 0 in both.
// - TEXCOORD_0: planar coordinates in metres in each surface's plane, for a material texture a user
//   may add (glTF numbers texture coordinate sets from 0, so the lightmap cannot be set 0 and 1 at
//   once without one).
// - TEXCOORD_1: the lightmap coordinates, as given: (0, 0) the top-left corner of the PNG, v down
//   (glTF's convention).
// - The lightmap PNG, embedded (bufferView, image/png), sampled bilinearly, clamped at the edges.
//   A lightmap of several pages: every page's PNG embedded, and one baked primitive and material
//   per page ("baked-0", "baked-1" ...; a single page's is "baked"), each emitting its own page.
//
// The material, and why: the patches' material is black base colour, metallic 0, roughness 1, and
// the lightmap as emissiveTexture on texCoord 1 with emissiveFactor 1. Emission is core glTF, so
// every viewer shows the lightmap unchanged by its own lights (little but a 4% dielectric sheen
// gets added). Base colour black matters: glTF multiplies COLOR_0 into the base colour, so the usual
// alternative — KHR_materials_unlit with the lightmap as base colour — would show lightmap × vertex
// colour, the bake twice over. Single-sided, as radiosity is: from outside, a wall's back is culled
// and the viewer sees into the box. Occluders: black, no emission.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "image/image.h"
#include "scene/mesher.h"
#include "scene/scene.h"

namespace radbake::exporter {

struct GlbBake {
  std::span<const glm::dvec3> vertex_radiosity;              // per mesh position, linear (display/vertex_radiosity.h)
  std::span<const glm::dvec2> lightmap_uv;                   // per mesh position, on its page
  std::vector<std::span<const std::uint8_t>> lightmap_pngs;  // [page], as encode_png_srgb made them
  image::ToneMap tone;                                       // the PNGs' tone map, applied to COLOR_0
  std::span<const int> lightmap_page = {};                   // per mesh position; empty: every one on page 0
};

// The .glb bytes. Throws std::invalid_argument on sizes that do not match the mesh, no PNG or an
// empty one, a page out of range, a non-finite or non-positive exposure, or a NaN radiosity.
std::vector<std::uint8_t> encode_scene_glb(const scene::Scene& scene, const scene::PatchMesh& mesh, const GlbBake& bake);

// encode_scene_glb, written atomically (host/io/atomic_file.h): std::runtime_error naming the path
// on failure, the old file untouched.
void write_scene_glb(const std::filesystem::path& path, const scene::Scene& scene, const scene::PatchMesh& mesh,
                     const GlbBake& bake);

}  // namespace radbake::exporter
