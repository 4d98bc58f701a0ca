// libFuzzer: a loaded scene cut into patches (quad grids, Rivara refinement, occluders). Input: a
// byte choosing the patch size (the scene's extent over 1 + b % 16), then an OBJ input as
// fuzz_obj takes it. Bounded so that a valid but large scene tests the mesher rather than the
// clock: inputs over 8 KiB are skipped, and so is a scene whose estimated patch count
// (per face: area / size² + perimeter / size + 1) is over 512. Checks every patch's indices,
// vertex count and area.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include <glm/geometric.hpp>

#include "fuzz_scene_files.h"
#include "scene/load_scene.h"
#include "scene/mesher.h"

namespace {

using namespace radbake::scene;

constexpr std::size_t kMaxInput = 8192;
constexpr double kMaxPatches = 512;

[[noreturn]] void finding(const char* what) {
  std::fprintf(stderr, "fuzz_mesher: %s\n", what);
  std::abort();
}

double estimated_patches(const Scene& scene, double size) {
  double total = 0;
  for (const Surface& s : scene.surfaces)
    for (const Face& f : s.faces) {
      double perimeter = 0;
      for (std::size_t k = 0; k < f.vertices.size(); ++k)
        perimeter += glm::distance(scene.positions[f.vertices[k]], scene.positions[f.vertices[(k + 1) % f.vertices.size()]]);
      total += 1 + perimeter / size;
    }
  for (const Surface& s : scene.surfaces) total += s.area / (size * size);
  return total;
}

void check(const Scene& scene, const PatchMesh& mesh) {
  const auto vertices = static_cast<int>(mesh.positions.size());
  for (const Patch& p : mesh.patches) {
    if (p.vertex_count != 3 && p.vertex_count != 4) finding("a patch with neither 3 nor 4 vertices");
    for (int k = 0; k < p.vertex_count; ++k)
      if (p.vertices[k] < 0 || p.vertices[k] >= vertices) finding("a patch vertex out of range");
    if (p.surface < 0 || p.surface >= static_cast<int>(scene.surfaces.size())) finding("a patch's surface out of range");
    if (p.material < 0 || p.material >= static_cast<int>(scene.materials.size())) finding("a patch's material out of range");
    if (!std::isfinite(p.area) || p.area < 0) finding("a patch with a negative or non-finite area");
  }
  for (const OccluderFace& f : mesh.occluder_faces)
    for (int v : f.vertices)
      if (v < 0 || v >= vertices) finding("an occluder vertex out of range");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1 || size > kMaxInput) return 0;
  LoadResult loaded;
  try {
    loaded = load_scene(radbake::fuzz::split("scene.obj", "scene.mtl", data + 1, size - 1));
  } catch (const SceneError&) {
    return 0;
  }
  const double patch_size = loaded.scene.extent() / (1 + data[0] % 16);
  if (!(patch_size > 0) || estimated_patches(loaded.scene, patch_size) > kMaxPatches) return 0;
  PatchMesh mesh;
  try {
    mesh = mesh_scene(loaded.scene, {patch_size});
  } catch (const std::invalid_argument&) {  // the mesher's refusals name the surface or the size
    return 0;
  }
  check(loaded.scene, mesh);
  return 0;
}
