// A lightmap atlas for a patch mesh: charts of one or more solved surfaces, packed without
// overlap on one page or several, with a gutter between charts that bake_lightmap fills by edge
// dilation.
//
// Texel convention: texel (x, y) is LinearImage pixel (x, y), row 0 at the top. It covers
// [x, x + 1) × [y, y + 1) in texel coordinates and its centre is (x + ½, y + ½). A UV is a texel
// coordinate divided by the atlas size: u = X / width, v = Y / height, (0, 0) the top-left corner
// of the image — glTF's TEXCOORD convention (an OpenGL-style consumer with v up uses 1 − v).
//
// - A chart is a set of surfaces of one material that meet at vertices, grown from the first
//   surface while every member's normal stays within chart_cone_degrees of the chart's mean normal
//   (chart_grouping.h): a curved surface (a sphere's triangles) shares a few charts, a box's walls
//   (90° apart) get one each. Each chart is its surfaces projected along the mean normal onto its
//   plane (chart_frame.h) at texels_per_unit, drawn as seen from the front (the frame's v axis up
//   the image); a member at angle θ to the mean is drawn at cos θ of the density across its tilt
//   (at the default 30°, at least 0.87 of it).
// - A chart's footprint is the rectangle of texels bilinear filtering can read from a point
//   inside the surface: the surface's bounding box with at least ½ texel on every side.
// - Footprints are `padding` texels apart (and that far from the atlas border); each chart's cell
//   is its footprint grown by padding / 2 (rounded down), so cells never overlap.
// - A texel whose centre lies inside a patch is covered by that patch (the first patch in mesh
//   order on a shared edge). Every other texel of a cell repeats the nearest covered texel of its
//   own chart; texels outside every cell stay black.
#pragma once

#include <vector>

#include <glm/vec2.hpp>

#include "lightmap/chart_frame.h"
#include "scene/mesher.h"

namespace radbake::lightmap {

struct AtlasOptions {
  // Texels per scene unit; 0: 4 / patch_size (a patch about 4 × 4 texels).
  double texels_per_unit = 0.0;
  // The atlas is at most this many texels wide and high; a density that would need more is
  // lowered (Atlas::texels_per_unit says what was used).
  int max_size = 4096;
  // Texels between two charts' footprints (≥ 2).
  int padding = 2;
  // Surfaces share a chart while their normals stay within this of its mean (0: one chart each).
  double chart_cone_degrees = 30.0;
};

struct TexelRect {
  int x = 0, y = 0;  // top-left texel
  int width = 0, height = 0;
};

struct Chart {
  int surface = 0;            // into Scene::surfaces: the first of `surfaces`
  std::vector<int> surfaces;  // every surface drawn in the chart, ascending
  ChartFrame frame;           // the plane and the surface's extent in it
  TexelRect footprint;        // the texels bilinear filtering can read from inside the surface
  TexelRect cell;             // the footprint and its share of the gutter: what dilation fills
  glm::dvec2 origin{0.0};     // texel coordinates of the frame's (min.x, max.y) corner
  std::vector<int> patches;   // into PatchMesh::patches
};

struct Atlas {
  int width = 0, height = 0;
  double texels_per_unit = 0.0;  // as used
  std::vector<Chart> charts;
  std::vector<int> surface_chart;  // [surface] → chart, -1 for occluders (no chart)
  // [vertex] → UV in [0, 1] (see the convention above); (0, 0) for vertices of occluders.
  std::vector<glm::dvec2> uv;
  // [y · width + x] → the patch whose area holds the texel's centre, -1 if none.
  std::vector<int> texel_patch;
  // [y · width + x] → the covered texel whose value this texel takes (itself when covered), -1
  // outside every cell.
  std::vector<int> texel_source;
  // Patches that hold no texel centre (their value shows only through filtering); 0 at the
  // default density for meshes the mesher makes.
  int patches_without_texel = 0;

  // Texel coordinates (not UV) of a point of a charted surface.
  glm::dvec2 texel_position(const Chart& chart, const glm::dvec3& point) const;
  // Texels some patch covers (texel_patch ≥ 0).
  std::size_t covered_texels() const;
};

// An atlas cut into pages no side of which exceeds max_size: each page is an Atlas of its own
// charts (surface_chart −1 and uv (0, 0) for what lies on other pages).
struct AtlasPages {
  std::vector<Atlas> pages;
  std::vector<int> surface_page;  // [surface] → page, -1 for occluders
  double texels_per_unit = 0.0;   // as used: the asked density unless one chart alone exceeds a page
  std::size_t charts() const;
  // [vertex] → its page's UV, and its page (-1 for occluders' vertices).
  std::vector<glm::dvec2> vertex_uv(const scene::PatchMesh& mesh) const;
  std::vector<int> vertex_page(const scene::PatchMesh& mesh) const;
};

// Throws std::invalid_argument for bad options (max_size < 1, padding < 2, a density not finite
// or negative) or when even one texel per chart would not fit max_size.
Atlas build_atlas(const scene::PatchMesh& mesh, const AtlasOptions& options = {});

// The atlas at the asked density, on as many pages as it needs (one when it fits max_size); the
// density is lowered only so far as the largest chart fits one page. Throws as build_atlas.
AtlasPages build_atlas_pages(const scene::PatchMesh& mesh, const AtlasOptions& options = {});

}  // namespace radbake::lightmap
