// A software rasteriser for the view: the mesh from a pinhole camera into a linear image,
// Gouraud-shaded from vertex radiosity, perspective-correct, z-buffered. Single-threaded: a view is
// a few thousand triangles.
//
// - Pixel (x, y) samples the ray through its centre, (x + ½, y + ½), row 0 at the top. Coverage is
//   half-open, so a pixel centre on an edge shared by two triangles belongs to exactly one.
// - Colour and depth are interpolated perspective-correctly (linear in 1/w): a value linear across a
//   triangle in the scene comes out exactly where each pixel's ray meets the triangle.
// - Triangles are clipped at a near plane 10⁻⁴ of the scene's size in front of the eye; nothing
//   is culled at a far plane.
// - Depth ties keep what was drawn first (patches in mesh order, then occluders).
// - What shows: the front of a patch, its vertex radiosity. The back of a patch: `back_face`,
//   black by default — radiosity is one-sided, nothing was solved for a patch's back, and a wall
//   seen from behind must not look lit. Occluders (surfaces that neither reflect nor emit): `occluder`,
//   black by default, which is their radiosity. Where nothing is hit: `background`, black.
#pragma once

#include <vector>

#include <glm/vec3.hpp>

#include "image/image.h"
#include "render/view_camera.h"
#include "render/view_triangles.h"
#include "scene/mesher.h"

namespace radbake::render {

struct RenderOptions {
  int width = 768;
  int height = 768;
  glm::vec3 back_face{0.0f};
  glm::vec3 occluder{0.0f};
  glm::vec3 background{0.0f};
};

// `vertex_values` holds one linear value per mesh position (display/vertex_radiosity.h). Throws
// std::invalid_argument on a bad size, an invalid camera or an image size outside 1..16384.
image::LinearImage render_view(const scene::PatchMesh& mesh, const std::vector<ViewTriangle>& triangles,
                               const std::vector<glm::dvec3>& vertex_values, const ViewCamera& camera,
                               const RenderOptions& options = {});

}  // namespace radbake::render
