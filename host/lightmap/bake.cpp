#include "lightmap/bake.h"

#include <stdexcept>
#include <string>

#include "lightmap/patch_interpolation.h"

namespace radbake::lightmap {

namespace {

glm::dvec3 smooth_value(const Atlas& atlas, const scene::PatchMesh& mesh, const std::vector<glm::dvec3>& per_vertex,
                        int patch_index, glm::dvec2 centre) {
  const scene::Patch& patch = mesh.patches[static_cast<std::size_t>(patch_index)];
  const Chart& chart = atlas.charts[static_cast<std::size_t>(atlas.surface_chart[static_cast<std::size_t>(patch.surface)])];
  PatchPolygon polygon;
  polygon.count = patch.vertex_count;
  for (int k = 0; k < patch.vertex_count; ++k)
    polygon.corners[static_cast<std::size_t>(k)] = atlas.texel_position(
        chart, mesh.positions[static_cast<std::size_t>(patch.vertices[static_cast<std::size_t>(k)])]);
  const std::array<double, 4> w = interpolation_weights(polygon, centre);
  glm::dvec3 value(0.0);
  for (int k = 0; k < patch.vertex_count; ++k)
    value += w[static_cast<std::size_t>(k)] * per_vertex[static_cast<std::size_t>(patch.vertices[static_cast<std::size_t>(k)])];
  return value;
}

}  // namespace

void check_values(const scene::PatchMesh& mesh, const LightmapValues& values, Shading shading) {
  if (shading == Shading::smooth && values.per_vertex.size() != mesh.positions.size())
    throw std::invalid_argument("lightmap: smooth shading needs one value per mesh vertex (" +
                                std::to_string(mesh.positions.size()) + "), got " + std::to_string(values.per_vertex.size()));
  if (shading == Shading::flat && values.per_patch.size() != mesh.patches.size())
    throw std::invalid_argument("lightmap: flat shading needs one value per patch (" + std::to_string(mesh.patches.size()) +
                                "), got " + std::to_string(values.per_patch.size()));
}

void copy_texel_sources(image::LinearImage& image, const std::vector<int>& texel_source) {
  for (std::size_t t = 0; t < texel_source.size(); ++t) {
    const int source = texel_source[t];
    if (source < 0 || static_cast<std::size_t>(source) == t) continue;
    const auto s = static_cast<std::size_t>(source) * 3;
    image.rgb[t * 3] = image.rgb[s], image.rgb[t * 3 + 1] = image.rgb[s + 1], image.rgb[t * 3 + 2] = image.rgb[s + 2];
  }
}

image::LinearImage bake_lightmap(const Atlas& atlas, const scene::PatchMesh& mesh, const LightmapValues& values,
                                 Shading shading) {
  check_values(mesh, values, shading);
  const std::size_t texels = static_cast<std::size_t>(atlas.width) * static_cast<std::size_t>(atlas.height);
  if (atlas.texel_patch.size() != texels || atlas.texel_source.size() != texels)
    throw std::invalid_argument("lightmap: the atlas's texel maps do not match its size");

  image::LinearImage image(atlas.width, atlas.height);
  // Covered texels first, then every texel copies its source (a covered texel, already set).
  for (std::size_t t = 0; t < texels; ++t) {
    const int patch = atlas.texel_patch[t];
    if (patch < 0) continue;
    const int x = static_cast<int>(t % static_cast<std::size_t>(atlas.width)),
              y = static_cast<int>(t / static_cast<std::size_t>(atlas.width));
    const glm::dvec3 value = shading == Shading::flat ? values.per_patch[static_cast<std::size_t>(patch)]
                                                      : smooth_value(atlas, mesh, values.per_vertex, patch, {x + 0.5, y + 0.5});
    image.set(x, y, glm::vec3(value));
  }
  copy_texel_sources(image, atlas.texel_source);
  return image;
}

}  // namespace radbake::lightmap
