// Cutting a scene's surfaces into patches: the unknowns of the radiosity solve.
//
// - Target size `patch_size` in scene units; the default is the scene's extent / 16, which cuts
//   each wall of the Cornell box 16 × 16 (the 1,280-patch open shell).
// - A surface made of convex quads (a wall, the Cornell ceiling around its light, a glTF wall of
//   two triangles that pair into one) becomes a grid of quads: every quad edge is cut into
//   ceil(length / patch_size) pieces (1% slack: see kPatchSizeSlack in scene/quad_grid.h), and opposite edges of a quad — hence
//   every edge of a strip of quads across the surface — get the same count, so neighbouring quads meet vertex to vertex.
// - Any other surface (triangles, n-gons, the two triangles of a split non-planar wall) is
//   triangulated and refined by longest-edge bisection (Rivara), which stays conforming, until no
//   edge is longer than √2 × patch_size (with the same 1% slack): a triangle patch is at most half
//   a patch-sized square, so a split wall gets twice as many patches as a gridded one, not four
//   times (bisection halves areas: a ≤ patch_size bound lands on quarter squares).
// - Before either, a surface is split where other geometry touches it (a box on the floor, a
//   cabinet against the wall: scene/contact_lines.h), so no patch straddles a contact: along whole
//   lines where the contacts are square to the surface (it stays a grid), along the contacts'
//   segments where one is at an angle (triangles, improved and merged so each holds a lightmap
//   texel); optionally its patch size is no larger than its own longest side / N
//   (scene/surface_size.h).
// - Either way vertices are shared across each surface (vertex interpolation works) and no vertex
//   lies inside another patch's edge (no T-junction inside a surface). Vertices are never shared
//   between surfaces: radiosity is discontinuous at a crease or a change of material.
// - Surfaces whose material neither reflects nor emits are not cut: their faces are handed on as
//   occluders, for visibility only.
// - A patch of a textured material gets its own reflectance: the material's times the mean of the
//   texels it covers (scene/patch_albedo.h), clamped to the scene's reflectance ceiling.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include <glm/vec3.hpp>

#include "scene/scene.h"
#include "scene/surface_size.h"

namespace radbake::scene {

// A triangle patch's longest edge may be this many patch sizes: the diagonal of a patch-sized square.
inline constexpr double kTriangleEdgeFactor = 1.4142135623730951;

// A triangle patch of a surface cut along contact segments is merged with a neighbour when its
// incircle is narrower than this many patch sizes (scene/contact_lines.h, merge_slivers): the
// atlas's default density is 4 texels per patch size (lightmap/atlas.h), and a disc of diameter
// √2 texels always holds a texel centre, so radius patch_size / (4√2).
inline constexpr double kMinInradius = 0.1767766952966369;

// MeshOptions::contact_grading's default: the reference meshes' own grading toward each cut
// (scenes/make_rooms.py). Of 0, 0.125, 0.25 and 0.5, 0.125 and 0.25 hold both furnished rooms
// within 1 % at high and 3 % at normal, and 0.25 is far the better at draft (the long room's worst
// surface 2.8 % against 8.9 %): docs/bench/furnished-rooms.md.
inline constexpr double kContactGrading = 0.25;

struct MeshOptions {
  double patch_size = 0.0;  // scene units; 0: default_patch_size(scene)
  // Relative to the scene's extent: geometry this close to a surface's plane touches it, and the
  // surface is split along it (scene/contact_lines.h). 0 splits along exact contacts only;
  // negative: no splitting (the grid rule alone).
  double contact_tolerance = 1e-3;
  // Beside each standing contact cut along a whole line, the first row of patches is this many
  // patch sizes wide (scene/contact_lines.h, graded_lines); 0: the grid alone.
  double contact_grading = kContactGrading;
  // Each surface's patches are at most its longest side / this (scene/surface_size.h), so a small
  // object gets patches of its own scale; 0: patch_size alone. Off by default: it cuts a small
  // surface finer than its neighbour (the Cornell light and its ceiling), and they then no longer
  // meet vertex to vertex; kMinPiecesAcross is the measured value to ask for.
  int min_pieces_across = 0;
};

// The scene's mesh scale / 16 (Scene::mesh_scale).
double default_patch_size(const Scene& scene);

struct Patch {
  std::array<int, 4> vertices{-1, -1, -1, -1};  // into PatchMesh::positions, counter-clockwise from the front
  int vertex_count = 0;                         // 3 or 4; vertices[3] is -1 for a triangle
  int surface = 0;                              // into Scene::surfaces
  int material = 0;                             // into Scene::materials
  double area = 0.0;                            // scene units²
  glm::dvec3 centroid{0.0};                     // the area centroid
  glm::dvec3 normal{0.0};                       // unit
  // A textured material's patch: its own reflectance (the material's × its texels' mean, at most
  // the ceiling). Empty: the material's.
  std::optional<glm::dvec3> textured_reflectance;
};

// A face of an occluder surface, uncut.
struct OccluderFace {
  int surface = 0;
  std::vector<int> vertices;  // into PatchMesh::positions
};

struct PatchMesh {
  double patch_size = 0.0;
  std::vector<glm::dvec3> positions;
  std::vector<int> vertex_surface;  // [vertex] → its surface (vertices belong to one surface)
  std::vector<Patch> patches;       // surface by surface, in Scene::surfaces order
  std::vector<int> occluder_surfaces;
  std::vector<OccluderFace> occluder_faces;
  bool grey = true;  // every solved patch has r = g = b (reflectance and emission): one channel

  int channel_count() const { return grey ? 1 : 3; }
};

// Throws std::invalid_argument for a patch size that would make more than 10 million patches.
PatchMesh mesh_scene(const Scene& scene, const MeshOptions& options = {});

}  // namespace radbake::scene
