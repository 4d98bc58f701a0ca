#include "display/vertex_radiosity.h"

#include <algorithm>
#include <stdexcept>

#include <gtest/gtest.h>

#include "scene/load_scene.h"

namespace radbake::display {
namespace {

using scene::Patch;
using scene::PatchMesh;

// A grid of quads in the z = 0 plane, facing +z, as the mesher lays one out: vertex (i, j) at
// (xs[i], ys[j]), patch (i, j) between columns i, i+1 and rows j, j+1, row by row.
PatchMesh grid(const std::vector<double>& xs, const std::vector<double>& ys, int surface = 0, PatchMesh mesh = {}) {
  const int first = static_cast<int>(mesh.positions.size());
  const int nx = static_cast<int>(xs.size());
  for (double y : ys)
    for (double x : xs) mesh.positions.push_back({x, y, 0.0}), mesh.vertex_surface.push_back(surface);
  auto at = [&](int i, int j) { return first + j * nx + i; };
  for (int j = 0; j + 1 < static_cast<int>(ys.size()); ++j)
    for (int i = 0; i + 1 < nx; ++i) {
      Patch p;
      p.vertices = {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)};
      p.vertex_count = 4;
      p.surface = surface;
      const double w = xs[static_cast<std::size_t>(i) + 1] - xs[static_cast<std::size_t>(i)];
      const double h = ys[static_cast<std::size_t>(j) + 1] - ys[static_cast<std::size_t>(j)];
      p.area = w * h;
      p.centroid = {xs[static_cast<std::size_t>(i)] + w / 2, ys[static_cast<std::size_t>(j)] + h / 2, 0.0};
      p.normal = {0.0, 0.0, 1.0};
      mesh.patches.push_back(p);
    }
  return mesh;
}

int vertex_at(const PatchMesh& mesh, double x, double y) {
  for (std::size_t v = 0; v < mesh.positions.size(); ++v)
    if (mesh.positions[v].x == x && mesh.positions[v].y == y) return static_cast<int>(v);
  ADD_FAILURE() << "no vertex at " << x << ", " << y;
  return 0;
}

// Three columns 1, 2 and 1 wide, three rows 1 high: vertices at x ∈ {0, 1, 3, 4}, y ∈ {0, 1, 2, 3};
// patch areas 1, 2, 1 in every row, centroids at x = 0.5, 2, 3.5 and y = 0.5, 1.5, 2.5.
// Patch values (red; blue is 10 − red, so the two channels clamp at different vertices):
//     row 2:  1  3  5
//     row 1:  4  8  2
//     row 0:  0  2  0
TEST(VertexRadiosity, MatchesHandComputedValuesOnAnUnevenGrid) {
  const PatchMesh mesh = grid({0, 1, 3, 4}, {0, 1, 2, 3});
  const std::vector<double> red = {0, 2, 0, 4, 8, 2, 1, 3, 5};
  std::vector<glm::dvec3> patches;
  for (double b : red) patches.push_back({b, b, 10.0 - b});
  const std::vector<glm::dvec3> b = vertex_radiosity(mesh, patches);
  ASSERT_EQ(b.size(), 16u);

  // {x, y, red before clamping}. Interior vertices, area-weighted averages of their four patches:
  //   (1,1): (1·0 + 2·2 + 1·4 + 2·8) / 6 = 4        (3,1): (2·2 + 1·0 + 2·8 + 1·2) / 6 = 11/3
  //   (1,2): (1·4 + 2·8 + 1·1 + 2·3) / 6 = 9/2      (3,2): (2·8 + 1·2 + 2·3 + 1·5) / 6 = 29/6
  // Boundary vertices: B̄ and c̄ over their patches, u the nearest interior vertex,
  // t = (v − u)·(c̄ − u) / |c̄ − u|², B = B_u + t (B̄ − B_u):
  //   (0,0): B̄ 0, c̄ (.5,.5), u (1,1), t 2: 4 + 2(0 − 4) = −4
  //   (1,0): B̄ (0 + 2·2)/3 = 4/3, c̄ (1.5,.5), u (1,1), t = (0,−1)·(.5,−.5)/.5 = 1: 4/3
  //   (3,0): B̄ 4/3, c̄ (2.5,.5), u (3,1), t 1: 4/3
  //   (4,0): B̄ 0, c̄ (3.5,.5), u (3,1), t 2: 11/3 − 2·11/3 = −11/3
  //   (0,1): B̄ 2, c̄ (.5,1), u (1,1), t 2: 4 + 2(2 − 4) = 0
  //   (0,2): B̄ 5/2, c̄ (.5,2), u (1,2), t 2: 9/2 + 2(5/2 − 9/2) = 1/2
  //   (0,3): B̄ 1, c̄ (.5,2.5), u (1,2), t 2: 9/2 + 2(1 − 9/2) = −5/2
  //   (1,3): B̄ (1 + 2·3)/3 = 7/3, c̄ (1.5,2.5), u (1,2), t 1: 7/3
  //   (3,3): B̄ (2·3 + 5)/3 = 11/3, c̄ (2.5,2.5), u (3,2), t 1: 11/3
  //   (4,3): B̄ 5, c̄ (3.5,2.5), u (3,2), t 2: 29/6 + 2(5 − 29/6) = 31/6
  //   (4,2): B̄ 7/2, c̄ (3.5,2), u (3,2), t 2: 29/6 + 2(7/2 − 29/6) = 13/6
  //   (4,1): B̄ 1, c̄ (3.5,1), u (3,1), t 2: 11/3 + 2(1 − 11/3) = −5/3
  struct Expected {
    double x, y, red;
  };
  const Expected expected[] = {
      {1, 1, 4.0},      {3, 1, 11.0 / 3},  {1, 2, 4.5},      {3, 2, 29.0 / 6}, {0, 0, -4.0}, {1, 0, 4.0 / 3},
      {3, 0, 4.0 / 3},  {4, 0, -11.0 / 3}, {0, 1, 0.0},      {0, 2, 0.5},      {0, 3, -2.5}, {1, 3, 7.0 / 3},
      {3, 3, 11.0 / 3}, {4, 3, 31.0 / 6},  {4, 2, 13.0 / 6}, {4, 1, -5.0 / 3},
  };
  for (const Expected& e : expected) {
    const glm::dvec3 got = b[static_cast<std::size_t>(vertex_at(mesh, e.x, e.y))];
    SCOPED_TRACE(testing::Message() << "vertex (" << e.x << ", " << e.y << ")");
    EXPECT_NEAR(got.r, std::max(e.red, 0.0), 1e-12);
    EXPECT_NEAR(got.g, std::max(e.red, 0.0), 1e-12);
    EXPECT_NEAR(got.b, std::max(10.0 - e.red, 0.0), 1e-12);  // 10 − red is never negative here
  }
}

TEST(VertexRadiosity, ClampsEachChannelAtZeroOnItsOwn) {
  // A steep fall towards x = 0 on a 3 × 1 ... 3 × 3 grid: red extrapolates below zero at the left
  // edge, blue (rising the other way) does not.
  const PatchMesh mesh = grid({0, 1, 2, 3}, {0, 1, 2, 3});
  std::vector<glm::dvec3> patches;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) patches.push_back({i == 0 ? 0.1 : 5.0, 0.0, i == 0 ? 5.0 : 0.1});
  const std::vector<glm::dvec3> b = vertex_radiosity(mesh, patches);
  // (0,1): B̄ 0.1, u (1,1) with B_u = (0.1 + 5)/2 = 2.55, t 2: 2.55 + 2(0.1 − 2.55) = −2.35 → 0.
  // Blue: B̄ 5, B_u 2.55: 2.55 + 2(5 − 2.55) = 7.45.
  const glm::dvec3 left = b[static_cast<std::size_t>(vertex_at(mesh, 0, 1))];
  EXPECT_EQ(left.r, 0.0);
  EXPECT_NEAR(left.b, 7.45, 1e-12);
  for (const glm::dvec3& v : b) EXPECT_GE(std::min({v.r, v.g, v.b}), 0.0);
}

TEST(VertexRadiosity, ReproducesAUniformFieldExactly) {
  const PatchMesh mesh = grid({0, 1, 3, 4, 4.5}, {0, 0.5, 2, 3});
  const glm::dvec3 value{0.25, 0.5, 0.75};  // binary fractions: exact whatever the weights
  const std::vector<glm::dvec3> b = vertex_radiosity(mesh, std::vector<glm::dvec3>(mesh.patches.size(), value));
  for (const glm::dvec3& v : b) EXPECT_EQ(v, value);
}

TEST(VertexRadiosity, ReproducesALinearFieldOnAnEvenGrid) {
  // f = 1 + 2x − y, sampled at the patch centroids, comes back at every vertex, corners included.
  const PatchMesh mesh = grid({0, 1, 2, 3, 4}, {0, 1, 2, 3});
  auto f = [](const glm::dvec3& p) { return 1.0 + 2.0 * p.x - p.y + 3.0; };  // + 3: never below 0
  std::vector<glm::dvec3> patches;
  for (const Patch& p : mesh.patches) patches.push_back(glm::dvec3(f(p.centroid)));
  const std::vector<glm::dvec3> b = vertex_radiosity(mesh, patches);
  for (std::size_t v = 0; v < b.size(); ++v) EXPECT_NEAR(b[v].r, f(mesh.positions[v]), 1e-12) << "vertex " << v;
}

TEST(VertexRadiosity, AStripWithNoInteriorVertexTakesTheAverage) {
  // Surface 0 a 2 × 2 grid (one interior vertex), surface 1 a 3 × 1 strip beside it (none): the
  // strip's vertices take the area-weighted average of their patches, untouched by surface 0.
  PatchMesh mesh = grid({0, 1, 2}, {0, 1, 2}, 0);
  mesh = grid({2, 3, 5, 6}, {0, 1}, 1, mesh);  // same x = 2 line as surface 0, but its own vertices
  const std::vector<glm::dvec3> patches = {glm::dvec3(9), glm::dvec3(9), glm::dvec3(9), glm::dvec3(9),
                                           glm::dvec3(1), glm::dvec3(4), glm::dvec3(7)};
  const std::vector<glm::dvec3> b = vertex_radiosity(mesh, patches);
  // Strip vertices 9..16: x = 2, 3, 5, 6 on y = 0 and y = 1; (3, y): (1·1 + 2·4) / 3 = 3,
  // (5, y): (2·4 + 1·7) / 3 = 5.
  const double expected[] = {1, 3, 5, 7, 1, 3, 5, 7};
  for (int k = 0; k < 8; ++k) EXPECT_DOUBLE_EQ(b[static_cast<std::size_t>(9 + k)].r, expected[k]) << "strip vertex " << k;
  for (int v = 0; v < 9; ++v) EXPECT_DOUBLE_EQ(b[static_cast<std::size_t>(v)].r, 9.0);
}

TEST(VertexRadiosity, OccluderVerticesGetZero) {
  PatchMesh mesh = grid({0, 1}, {0, 1});
  mesh.positions.push_back({5, 5, 5});
  mesh.vertex_surface.push_back(1);
  const std::vector<glm::dvec3> b = vertex_radiosity(mesh, {glm::dvec3(2)});
  ASSERT_EQ(b.size(), 5u);
  EXPECT_EQ(b[4], glm::dvec3(0.0));
  EXPECT_EQ(b[0], glm::dvec3(2.0));
}

TEST(VertexRadiosity, RefusesAWrongNumberOfPatchValues) {
  const PatchMesh mesh = grid({0, 1, 2}, {0, 1});
  EXPECT_THROW(vertex_radiosity(mesh, {glm::dvec3(1)}), std::invalid_argument);
}

// The real mesher's output: the project's Cornell box, quads and (on the split left wall)
// triangles. A uniform field stays uniform at every patch vertex; the right wall, a rectangle cut
// into an even 16 × 16 grid, reproduces a linear field. (The floor would not: it is a trapezoid,
// its patches differ in width, and area weighting then shifts interior values by ~5e-4 on ~200.)
TEST(VertexRadiosity, TheMeshedCornellBoxKeepsUniformAndLinearFields) {
  const scene::LoadResult loaded = scene::load_scene(RADBAKE_PROJECT_SCENES "/cornell-box.obj");
  const PatchMesh mesh = scene::mesh_scene(loaded.scene);
  const std::vector<glm::dvec3> uniform = vertex_radiosity(mesh, std::vector<glm::dvec3>(mesh.patches.size(), glm::dvec3(0.375)));
  for (const Patch& p : mesh.patches)
    for (int k = 0; k < p.vertex_count; ++k)  // exact but for the rounding of sums of unequal areas
      EXPECT_NEAR(uniform[static_cast<std::size_t>(p.vertices[static_cast<std::size_t>(k)])].r, 0.375, 1e-15);

  int wall = -1;
  for (std::size_t s = 0; s < loaded.scene.surfaces.size(); ++s)
    if (loaded.scene.surfaces[s].name == "right_wall") wall = static_cast<int>(s);
  ASSERT_GE(wall, 0);
  auto f = [](const glm::dvec3& p) { return 100.0 + 0.25 * p.y + 0.125 * p.z; };
  std::vector<glm::dvec3> linear;
  for (const Patch& p : mesh.patches) linear.push_back(glm::dvec3(f(p.centroid)));
  const std::vector<glm::dvec3> b = vertex_radiosity(mesh, linear);
  int checked = 0;
  for (std::size_t v = 0; v < mesh.positions.size(); ++v)
    if (mesh.vertex_surface[v] == wall) {
      EXPECT_NEAR(b[v].r, f(mesh.positions[v]), 1e-9);
      ++checked;
    }
  EXPECT_EQ(checked, 17 * 17);
}

}  // namespace
}  // namespace radbake::display
