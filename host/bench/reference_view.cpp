#include "bench/reference_view.h"

#include "display/vertex_radiosity.h"
#include "render/rasteriser.h"
#include "render/view_triangles.h"

namespace radbake::bench {

namespace {

// A second render with markers instead of radiosity: +1 at the vertices of patches that do not
// emit, −1 at those of lights and for backs, occluders and background. A pixel is lit surface when
// it comes out +1 (vertices belong to one surface, so a triangle never mixes the two markers).
PixelMask lit_surface_pixels(const scene::Scene& scene, const scene::PatchMesh& mesh,
                             const std::vector<render::ViewTriangle>& triangles, const render::ViewCamera& camera,
                             const render::RenderOptions& options) {
  std::vector<glm::dvec3> marker(mesh.positions.size(), glm::dvec3(-1.0));
  for (const scene::Patch& p : mesh.patches) {
    const glm::dvec3 e = scene.materials.at(static_cast<std::size_t>(p.material)).emission;
    const double value = (e.x > 0 || e.y > 0 || e.z > 0) ? -1.0 : 1.0;
    for (int k = 0; k < p.vertex_count; ++k)
      marker[static_cast<std::size_t>(p.vertices[static_cast<std::size_t>(k)])] = glm::dvec3(value);
  }
  render::RenderOptions marked = options;
  marked.back_face = marked.occluder = marked.background = glm::vec3(-1.0f);
  const image::LinearImage m = render::render_view(mesh, triangles, marker, camera, marked);
  const auto lit = [&](int x, int y) { return x >= 0 && y >= 0 && x < m.width && y < m.height && m.at(x, y).x > 0.5f; };
  PixelMask compared(static_cast<std::size_t>(m.width) * static_cast<std::size_t>(m.height), 0);
  for (int y = 0; y < m.height; ++y)
    for (int x = 0; x < m.width; ++x)
      compared[static_cast<std::size_t>(y) * static_cast<std::size_t>(m.width) + static_cast<std::size_t>(x)] = lit(x, y) &&
                                                                                                                lit(x - 1, y) &&
                                                                                                                lit(x + 1, y) &&
                                                                                                                lit(x, y - 1) &&
                                                                                                                lit(x, y + 1);
  return compared;
}

}  // namespace

RenderedView render_field_view(const scene::Scene& scene, const scene::PatchMesh& mesh, const std::vector<glm::dvec3>& radiosity,
                               const render::ViewCamera& camera, int width, int height) {
  const std::vector<render::ViewTriangle> triangles = render::view_triangles(scene, mesh);
  render::RenderOptions options;
  options.width = width;
  options.height = height;
  RenderedView view;
  view.image = render::render_view(mesh, triangles, display::vertex_radiosity(mesh, radiosity), camera, options);
  view.compared = lit_surface_pixels(scene, mesh, triangles, camera, options);
  return view;
}

}  // namespace radbake::bench
