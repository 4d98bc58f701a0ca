// Loading a scene file: Wavefront OBJ (+ MTL) and glTF 2.0 (.gltf, .glb).
//
// One entry, load_scene(path, options), and its twin for a file held in memory (the fuzz
// targets'). What each format's values mean:
// - OBJ: Kd is the reflectance, Ke the emission (tinyobjloader reads both); map_Kd (beside its
//   MTL, with its -clamp, -s and -o) multiplies Kd by the texels under each patch. No units, no camera.
// - glTF: baseColorFactor (RGB) is the reflectance, times baseColorTexture's texels (on its texCoord
//   set, with its sampler's wrap modes) under each patch; emissiveFactor ×
//   KHR_materials_emissive_strength the emission (an emissive texture is ignored, noted); metres by
//   the specification; the first camera node met in the scene becomes the camera.
// - Textures (scene/texture.h, scene/patch_albedo.h): decoded by stb_image, sRGB to linear; a
//   patch's reflectance is the factor times the exact mean of the texels it covers, then the
//   reflectance ceiling. A missing or undecodable texture is warned (file, material, texture path,
//   fallback) and the factor alone is used; faces of a textured material without texture
//   coordinates read the factor alone (noted).
//
// What real files get (each one reported as a Diagnostic, see scene/diagnostic.h):
// - Refused (SceneError "file:line: reason"): a face with fewer than 3 vertices; a vertex index out
//   of range (relative ones too: tinyobjloader accepts both silently, so the OBJ text is scanned for
//   them); a coordinate that is NaN or infinite (tinyobjloader reads "nan" as 0); a face that
//   crosses itself; a material value that is not a number; a scene with no face, none with an
//   area, or nothing but occluders.
// - Fixed: a reflectance channel above max_reflectance (kReflectanceCeiling) is clamped to it, naming
//   the material (a textured material's factor is not: each patch's factor × texels is, and the
//   bake's report counts those patches) — ρ = 1 makes a closed scene's system singular and an iterative solve diverge;
//   negative values are clamped to 0. A non-planar polygon (a vertex farther than the tolerance from
//   its mean plane) is split into triangles, a quad along the diagonal whose triangles fold least
//   (ties to the shorter diagonal), and the deviation is reported; its triangles stay one surface.
//   A face whose winding opposes the coplanar faces it shares edges with is flipped (the larger area
//   decides which way is right). A vertex of a coplanar neighbour lying on an edge is inserted into
//   that edge (no T-junction inside a surface). Faces without a material (missing .mtl, an
//   undefined usemtl name, a glTF primitive without one) get a grey default, reflectance 0.5.
// - Dropped: a face with no area; a coplanar face lying inside another one when it faces the other
//   way (the reversed block footprints on cornell_box.obj's floor), duplicates it with the same
//   material, or only occludes (the Williams box's block bases on the floor) — coplanar overlap
//   would otherwise count that area twice and confuse visibility. Surfaces whose material neither
//   reflects nor emits stay in the scene as occluders and are reported as not solved.
// - Warned: coplanar faces that overlap only partly, or an inset of another solved material (a
//   light panel on a ceiling): both kept, with the advice to cut the outer face; vertices no face
//   uses, by object (the box's front wall with vertices and no face); a usemtl name no library
//   defines; a missing material library; a scene that emits nothing.
// - Noted: units. OBJ has none: a scene whose extent is 100 units or more is read as millimetres
//   (a 0.1 m to 100 m scene), smaller ones as metres; --units (metres_per_unit) overrides and glTF
//   is metres. Coordinates are never rescaled: patch sizes and tolerances stay in scene units.
//   Also noted: OBJ lines and points and glTF point or line primitives (ignored: no area), glTF
//   emissive textures (ignored: the factor is used), tinygltf's own warnings.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "scene/diagnostic.h"
#include "scene/scene.h"

namespace radbake::scene {

// The reflectance ceiling. Southwell shoots the patch with the most unshot power, at least U/n of
// the unshot total U, and a shot leaves at most g = max ρ·r of what it shoots (r ≤ 1 the row sum),
// so U falls at least by (1 − (1 − g)/n) a shot: n·ln(1/tol)/(1 − g) shots reach the tolerance.
// At 0.98 that is 576 shots a patch at tol 1e-5 (high), 461 at 1e-4, 346 at 1e-3; at 0.999 it was
// 11,513 (README "Reflectance ceiling"). White paint reflects about 0.8 to 0.9: no real wall is
// clamped, only the Kd 1 1 1 of exported files.
inline constexpr double kReflectanceCeiling = 0.98;

struct LoadOptions {
  // Metres per scene unit (--units); empty: the format's (glTF) or a guess from the extent (OBJ).
  std::optional<double> metres_per_unit;
  // Reflectance above this is clamped to it (with a warning): never 1, never more.
  double max_reflectance = kReflectanceCeiling;
  // Reflectance (grey) of the material given to faces that have none.
  double default_reflectance = 0.5;
  // Relative to the scene's extent: points closer than this are welded, a polygon whose vertices
  // stray farther from its plane is not planar, faces closer than this to each other's plane share it.
  double tolerance = 1e-6;
};

struct LoadResult {
  Scene scene;
  std::vector<Diagnostic> warnings;  // in the order met; every fix, drop, guess and warning
};

// Throws SceneError for malformed input or an unreadable file.
LoadResult load_scene(const std::filesystem::path& path, const LoadOptions& options = {});

// A scene file held in memory with the files it names. `name` is how messages name it, and its
// extension picks the format; `beside` holds each file by the name the scene gives it (`mtllib
// scene.mtl`, a buffer's uri "buffer.bin"); a name it lacks is a missing file.
struct InMemoryScene {
  std::string name;
  std::string bytes;
  std::map<std::string, std::string> beside;
};

// The same loading as from a path, without touching the disk.
LoadResult load_scene(const InMemoryScene& file, const LoadOptions& options = {});

}  // namespace radbake::scene
