#include "render/rasteriser.h"

#include <cmath>

#include <gtest/gtest.h>

#include "test_meshes.h"

namespace radbake::render {
namespace {

using testing::quads;
using testing::scene_for;

std::vector<glm::dvec3> values_of(const scene::PatchMesh& mesh, double (*f)(const glm::dvec3&)) {
  std::vector<glm::dvec3> v;
  for (const glm::dvec3& p : mesh.positions) v.push_back({f(p), 2.0 * f(p), 3.0 * f(p)});
  return v;
}

image::LinearImage render(const scene::PatchMesh& mesh, const std::vector<glm::dvec3>& values, const ViewCamera& camera,
                          const RenderOptions& options) {
  return render_view(mesh, view_triangles(scene_for(mesh, static_cast<int>(mesh.patches.size())), mesh), values, camera, options);
}

// A quad in z = 0 seen head-on from (0, 0, 1) with a 90° vertical field of view into 16 × 12
// pixels: tan(45°) = 1 up, 16/12 across, so the centre of pixel (px, py) looks at
// X = (px + ½ − 8) / 6, Y = (6 − py − ½) / 6 on the quad's plane.
// The quad spans x ∈ (−0.6, 0.4), y ∈ (−0.3, 0.5): columns with 3.9 < px < 9.9, i.e. 4..9, and rows
// with 2.5 < py < 7.3, i.e. 3..7 — 30 pixels, no centre on an edge.
// Vertex values f = 2 + X + Y/2 (× 1, 2, 3 per channel) are linear, so each of the quad's two
// triangles reproduces f exactly at every covered pixel centre.
TEST(Rasteriser, AQuadSeenHeadOnCoversThePredictedPixelsWithInterpolatedValues) {
  const scene::PatchMesh mesh = quads({{{{-0.6, -0.3, 0}, {0.4, -0.3, 0}, {0.4, 0.5, 0}, {-0.6, 0.5, 0}}}});
  auto f = [](const glm::dvec3& p) { return 2.0 + p.x + 0.5 * p.y; };
  const image::LinearImage image = render(mesh, values_of(mesh, f), {{0, 0, 1}, {0, 0, 0}, {0, 1, 0}, 90.0},
                                          {.width = 16, .height = 12});
  ASSERT_EQ(image.width, 16);
  ASSERT_EQ(image.height, 12);
  int covered = 0;
  for (int py = 0; py < 12; ++py)
    for (int px = 0; px < 16; ++px) {
      const glm::vec3 c = image.at(px, py);
      const bool inside = px >= 4 && px <= 9 && py >= 3 && py <= 7;
      if (!inside) {
        EXPECT_EQ(c, glm::vec3(0.0f)) << "pixel " << px << ", " << py;
        continue;
      }
      ++covered;
      const double expected = f({(px + 0.5 - 8.0) / 6.0, (6.0 - py - 0.5) / 6.0, 0.0});
      EXPECT_NEAR(c.r, expected, 1e-6) << "pixel " << px << ", " << py;
      EXPECT_NEAR(c.g, 2.0 * expected, 2e-6);
      EXPECT_NEAR(c.b, 3.0 * expected, 3e-6);
    }
  EXPECT_EQ(covered, 30);
}

// A floor at y = −1 running from behind the eye (z = 2, so it is clipped at the near plane) to
// z = −20, seen from the origin looking down −z: depth along the floor varies twentyfold, so
// interpolation that is not perspective-correct is off by far more than the tolerance. Every pixel
// whose ray meets the floor must show f at the meeting point; every other pixel the background.
TEST(Rasteriser, InterpolatesPerspectiveCorrectlyAndClipsAtTheNearPlane) {
  const scene::PatchMesh mesh = quads({{{{-3, -1, 2}, {3, -1, 2}, {3, -1, -20}, {-3, -1, -20}}}});
  auto f = [](const glm::dvec3& p) { return 1.0 + 0.25 * p.x - 0.1 * p.z; };
  const int n = 32;
  RenderOptions options{.width = n, .height = n};
  options.background = {-1.0f, -1.0f, -1.0f};
  const image::LinearImage image = render(mesh, values_of(mesh, f), {{0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 90.0}, options);
  int on_floor = 0;
  for (int py = 0; py < n; ++py)
    for (int px = 0; px < n; ++px) {
      const glm::dvec3 dir{2.0 * (px + 0.5) / n - 1.0, 1.0 - 2.0 * (py + 0.5) / n, -1.0};
      const glm::vec3 c = image.at(px, py);
      if (dir.y >= 0.0) {
        EXPECT_EQ(c.r, -1.0f) << "pixel " << px << ", " << py << " is above the horizon";
        continue;
      }
      const glm::dvec3 hit = dir * (-1.0 / dir.y);
      const double margin = std::min({hit.x + 3.0, 3.0 - hit.x, hit.z + 20.0});
      if (std::abs(margin) < 1e-9) continue;  // a centre on the floor's edge: either answer is right
      if (margin < 0.0) {
        EXPECT_EQ(c.r, -1.0f) << "pixel " << px << ", " << py << " misses the floor";
        continue;
      }
      ++on_floor;
      EXPECT_NEAR(c.r, f(hit), 1e-5 * f(hit)) << "pixel " << px << ", " << py;
    }
  EXPECT_GT(on_floor, 200);
}

// Two facing quads, the near one (value 1) in front of the middle of the far one (value 2): the
// overlap shows the near one whichever is drawn first.
TEST(Rasteriser, TheNearerOfTwoQuadsWinsInEitherDrawingOrder) {
  const std::array<glm::dvec3, 4> near_quad{{{-0.5, -0.5, -1}, {0.5, -0.5, -1}, {0.5, 0.5, -1}, {-0.5, 0.5, -1}}};
  const std::array<glm::dvec3, 4> far_quad{{{-3, -3, -3}, {3, -3, -3}, {3, 3, -3}, {-3, 3, -3}}};
  for (bool near_first : {true, false}) {
    const scene::PatchMesh mesh = near_first ? quads({near_quad, far_quad}) : quads({far_quad, near_quad});
    std::vector<glm::dvec3> values;
    for (const glm::dvec3& p : mesh.positions) values.push_back(glm::dvec3(p.z == -1 ? 1.0 : 2.0));
    const image::LinearImage image = render(mesh, values, {{0, 0, 0}, {0, 0, -1}, {0, 1, 0}, 90.0}, {.width = 20, .height = 20});
    // The near quad covers |x|, |y| < 0.5 at depth 1: pixels 5..14 in both directions; the far one
    // (|x| < 3 at depth 3) covers the whole image.
    for (int y = 0; y < 20; ++y)
      for (int x = 0; x < 20; ++x) {
        const bool near_pixel = x >= 5 && x <= 14 && y >= 5 && y <= 14;
        EXPECT_FLOAT_EQ(image.at(x, y).r, near_pixel ? 1.0f : 2.0f)
            << "pixel " << x << ", " << y << (near_first ? " near first" : " far first");
      }
  }
}

TEST(Rasteriser, DrawsBackFacesAndOccludersInTheirColours) {
  // Quad 0 faces away from the eye (its front is −z, the eye on +z); an occluder triangle sits in
  // front of its left half.
  scene::PatchMesh mesh = quads({{{{-1, -1, 0}, {-1, 1, 0}, {1, 1, 0}, {1, -1, 0}}}});
  const int first = static_cast<int>(mesh.positions.size());
  for (const glm::dvec3& p : {glm::dvec3(-2, -2, 0.5), glm::dvec3(0, -2, 0.5), glm::dvec3(0, 2, 0.5), glm::dvec3(-2, 2, 0.5)})
    mesh.positions.push_back(p), mesh.vertex_surface.push_back(1);
  mesh.occluder_surfaces = {1};
  mesh.occluder_faces.push_back({1, {first, first + 1, first + 2, first + 3}});
  const std::vector<glm::dvec3> values(mesh.positions.size(), glm::dvec3(5.0));
  const std::vector<ViewTriangle> triangles = view_triangles(scene_for(mesh, 2), mesh);
  ASSERT_EQ(triangles.size(), 4u);
  const ViewCamera camera{{0, 0, 2}, {0, 0, 0}, {0, 1, 0}, 90.0};

  RenderOptions options{.width = 8, .height = 8};
  options.back_face = {0.25f, 0.5f, 0.75f};
  options.occluder = {0.125f, 0.0f, 0.0f};
  const image::LinearImage image = render_view(mesh, triangles, values, camera, options);
  // At depth 2 the image spans |x| < 2; the quad |x| < 1: columns 2..5; the occluder at depth 1.5
  // covers x < 0: columns 0..3 (its right edge at x = 0 is column 4's left border).
  EXPECT_EQ(image.at(2, 3), options.occluder);
  EXPECT_EQ(image.at(4, 3), options.back_face);
  EXPECT_EQ(image.at(5, 4), options.back_face);
  EXPECT_EQ(image.at(6, 4), glm::vec3(0.0f));  // background

  const image::LinearImage plain = render_view(mesh, triangles, values, camera, {.width = 8, .height = 8});
  EXPECT_EQ(plain.at(4, 3), glm::vec3(0.0f));  // backs are black by default, and so are occluders
  EXPECT_EQ(plain.at(2, 3), glm::vec3(0.0f));
}

TEST(Rasteriser, RefusesBadSizesAndCameras) {
  const scene::PatchMesh mesh = quads({{{{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}}}});
  const std::vector<ViewTriangle> triangles = view_triangles(scene_for(mesh, 1), mesh);
  const ViewCamera camera{{0, 0, 2}, {0, 0, 0}, {0, 1, 0}, 90.0};
  EXPECT_THROW(render_view(mesh, triangles, {glm::dvec3(1)}, camera), std::invalid_argument);
  const std::vector<glm::dvec3> values(4, glm::dvec3(1));
  EXPECT_THROW(render_view(mesh, triangles, values, camera, {.width = 0, .height = 8}), std::invalid_argument);
  EXPECT_THROW(render_view(mesh, triangles, values, {{0, 0, 2}, {0, 0, 2}, {0, 1, 0}, 90.0}), std::invalid_argument);
}

}  // namespace
}  // namespace radbake::render
