#include "cornell_bake.h"

#include "display/vertex_radiosity.h"
#include "image/image.h"
#include "scene/load_scene.h"

namespace radbake::exporter::testing {

CornellBake::CornellBake(const std::filesystem::path& path) {
  scene = scene::load_scene(path).scene;
  mesh = scene::mesh_scene(scene);
  std::vector<glm::dvec3> patches;
  for (const scene::Patch& p : mesh.patches) {
    const scene::Material& m = scene.materials[static_cast<std::size_t>(p.material)];
    patches.push_back(m.reflectance * (0.2 + p.centroid.y / scene.extent()) + m.emission);
  }
  vertex_radiosity = display::vertex_radiosity(mesh, patches);
  const scene::Bounds b = scene.bounds();
  for (const glm::dvec3& p : mesh.positions)
    lightmap_uv.push_back({(p.x - b.min.x) / (b.max.x - b.min.x), (p.z - b.min.z) / (b.max.z - b.min.z)});
  image::LinearImage atlas(8, 4);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 8; ++x) atlas.set(x, y, {x / 8.0f, y / 4.0f, 0.5f});
  lightmap_png = image::encode_png_srgb(atlas, {1.0, image::ToneCurve::clamp});
}

}  // namespace radbake::exporter::testing
