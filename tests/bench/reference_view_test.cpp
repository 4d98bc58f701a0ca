#include "bench/reference_view.h"

#include <cmath>
#include <cstddef>
#include <filesystem>

#include <gtest/gtest.h>

#include "render/choose_camera.h"
#include "render/view_triangles.h"
#include "scene/load_scene.h"

namespace radbake::bench {
namespace {

const scene::Scene& cornell_box() {
  static const scene::Scene s = scene::load_scene(std::filesystem::path(RADBAKE_PROJECT_SCENES) / "cornell-box.obj").scene;
  return s;
}

bool emits(const scene::Scene& s, const scene::Patch& p) {
  const glm::dvec3 e = s.materials.at(static_cast<std::size_t>(p.material)).emission;
  return e.x > 0 || e.y > 0 || e.z > 0;
}

// 1 on every patch that does not emit, `light` on the lights.
std::vector<glm::dvec3> flat_field(const scene::Scene& s, const scene::PatchMesh& mesh, double light) {
  std::vector<glm::dvec3> b;
  for (const scene::Patch& p : mesh.patches) b.push_back(glm::dvec3(emits(s, p) ? light : 1.0));
  return b;
}

render::ViewCamera camera_of(const scene::PatchMesh& mesh) {
  return render::default_camera(mesh, render::view_triangles(cornell_box(), mesh), 1.0).camera;
}

TEST(ReferenceView, ComparesOnlyLitSurfaceAwayFromLightsAndEdges) {
  const scene::Scene& s = cornell_box();
  const scene::PatchMesh mesh = scene::mesh_scene(s, {s.extent() / 6});
  // Lights a thousand times the walls: a compared pixel on or beside a light would show it.
  const RenderedView v = render_field_view(s, mesh, flat_field(s, mesh, 1000), camera_of(mesh), 96, 96);
  std::size_t compared = 0;
  for (int y = 0; y < 96; ++y)
    for (int x = 0; x < 96; ++x) {
      if (!v.compared[static_cast<std::size_t>(y * 96 + x)]) continue;
      ++compared;
      EXPECT_NEAR(luminance(v.image.at(x, y)), 1.0, 1e-5) << "pixel " << x << "," << y;
    }
  // The box fills most of the default view from its open side, but not all of it (the background).
  EXPECT_GT(compared, 96u * 96u / 2);
  EXPECT_LT(compared, 96u * 96u);
}

TEST(ReferenceView, AFieldTheMeshCanHoldExactlyLooksTheSameFromEveryMesh) {
  // A uniform field has uniform vertex radiosity on any mesh (the boundary rule extrapolates a
  // constant to itself), so two meshes' views agree on every compared pixel: the metric measures
  // the solution, not the triangulation.
  const scene::Scene& s = cornell_box();
  const scene::PatchMesh coarse = scene::mesh_scene(s, {s.extent() / 4});
  const scene::PatchMesh fine = scene::mesh_scene(s, {s.extent() / 9});
  const render::ViewCamera camera = camera_of(fine);
  const RenderedView ref = render_field_view(s, fine, flat_field(s, fine, 50), camera, 128, 128);
  const RenderedView view = render_field_view(s, coarse, flat_field(s, coarse, 50), camera, 128, 128);
  const ViewDifference d = view_difference(view.image, ref.image, ref.compared);
  EXPECT_LT(d.rms, 1e-6);
  EXPECT_LT(d.p99, 1e-6);
  // And a field twice as bright on the coarse mesh is 100 % off.
  std::vector<glm::dvec3> doubled = flat_field(s, coarse, 50);
  for (glm::dvec3& b : doubled) b *= 2.0;
  const ViewDifference twice = view_difference(render_field_view(s, coarse, doubled, camera, 128, 128).image, ref.image,
                                               ref.compared);
  EXPECT_NEAR(twice.rms, 1.0, 1e-5);
  EXPECT_NEAR(twice.p99, 1.0, 1e-5);
}

}  // namespace
}  // namespace radbake::bench
