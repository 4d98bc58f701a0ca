#include <cmath>
#include <limits>
#include <stdexcept>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "atlas_checks.h"
#include "lightmap/bake.h"
#include "small_meshes.h"

namespace radbake::lightmap {
namespace {

using namespace testing;

// The affine map between a planar surface's positions and its texel coordinates, from three of
// its vertices' UVs: what the UVs promise, independent of how the atlas computed them.
struct SurfaceMap {
  glm::dvec3 p0, dp1, dp2;
  glm::dvec2 t0, dt1, dt2;
  glm::dvec3 world(glm::dvec2 texel) const {
    const glm::dvec2 d = texel - t0;
    const double det = dt1.x * dt2.y - dt1.y * dt2.x;
    const double a = (d.x * dt2.y - d.y * dt2.x) / det, b = (dt1.x * d.y - dt1.y * d.x) / det;
    return p0 + a * dp1 + b * dp2;
  }
  glm::dvec2 texel(glm::dvec3 p) const {
    // Exact for a point of the plane: solve p − p0 = a·dp1 + b·dp2 by least squares.
    const glm::dvec3 d = p - p0;
    const double g11 = glm::dot(dp1, dp1), g12 = glm::dot(dp1, dp2), g22 = glm::dot(dp2, dp2);
    const double r1 = glm::dot(d, dp1), r2 = glm::dot(d, dp2), det = g11 * g22 - g12 * g12;
    return t0 + ((r1 * g22 - r2 * g12) / det) * dt1 + ((g11 * r2 - g12 * r1) / det) * dt2;
  }
};

SurfaceMap surface_map(const Atlas& atlas, const scene::PatchMesh& mesh, int patch) {
  const scene::Patch& p = mesh.patches[static_cast<std::size_t>(patch)];
  const auto position = [&](int k) { return mesh.positions[static_cast<std::size_t>(p.vertices[static_cast<std::size_t>(k)])]; };
  const std::vector<glm::dvec2> t = texel_corners(atlas, mesh, patch);
  return {position(0), position(1) - position(0), position(2) - position(0), t[0], t[1] - t[0], t[2] - t[0]};
}

glm::vec3 pixel(const image::LinearImage& image, std::size_t t) {
  return image.at(static_cast<int>(t % static_cast<std::size_t>(image.width)),
                  static_cast<int>(t / static_cast<std::size_t>(image.width)));
}

LightmapValues distinct_patch_values(const scene::PatchMesh& mesh) {
  LightmapValues values;
  for (std::size_t p = 0; p < mesh.patches.size(); ++p)
    values.per_patch.push_back(
        {static_cast<double>(p) + 1.0, 0.25 * static_cast<double>(p), static_cast<double>(mesh.patches[p].surface)});
  return values;
}

TEST(BakeFlat, EveryCoveredTexelIsThePatchUnderItsCentreExactly) {
  const scene::PatchMesh mesh = mixed_mesh();
  const Atlas atlas = build_atlas(mesh);
  const LightmapValues values = distinct_patch_values(mesh);
  const image::LinearImage image = bake_lightmap(atlas, mesh, values, Shading::flat);
  ASSERT_EQ(image.width, atlas.width);
  ASSERT_EQ(image.height, atlas.height);
  int checked = 0;
  for (int p = 0; p < static_cast<int>(mesh.patches.size()); ++p) {
    const std::vector<glm::dvec2> corners = texel_corners(atlas, mesh, p);
    for (int y = 0; y < atlas.height; ++y)
      for (int x = 0; x < atlas.width; ++x) {
        // Strictly inside (a centre on a shared edge may go to either patch).
        if (!inside_convex(corners, {x + 0.5, y + 0.5}, 1e-6)) continue;
        EXPECT_EQ(image.at(x, y), glm::vec3(values.per_patch[static_cast<std::size_t>(p)]))
            << "texel " << x << ", " << y << " in patch " << p;
        ++checked;
      }
  }
  // 6 + 4 + 4 patches of 16 texels each at 4 texels per unit (the tapered ones more or less)
  // and two triangles: far more than a handful.
  EXPECT_GT(checked, 200);
}

TEST(BakeSmooth, InterpolatesAffineValuesExactlyOnQuadsOfAnyShapeAndTriangles) {
  // Values affine in position are reproduced exactly by bilinear interpolation on any quad (the
  // weights sum to 1 and reproduce the point) and by barycentric on a triangle: a wrong inverse
  // bilinear map shows as a wrong value.
  const scene::PatchMesh mesh = mixed_mesh();
  const Atlas atlas = build_atlas(mesh);
  const auto affine = [](glm::dvec3 p) {
    return glm::dvec3(1.0 + 2.0 * p.x - p.y, 0.5 * p.y + 3.0 * p.z, 2.0 + p.x + p.y + p.z);
  };
  LightmapValues values;
  for (const glm::dvec3& p : mesh.positions) values.per_vertex.push_back(affine(p));
  const image::LinearImage image = bake_lightmap(atlas, mesh, values);
  for (std::size_t t = 0; t < atlas.texel_patch.size(); ++t) {
    const int p = atlas.texel_patch[t];
    if (p < 0) continue;
    const glm::dvec2 centre(static_cast<double>(t % static_cast<std::size_t>(atlas.width)) + 0.5,
                            static_cast<double>(t / static_cast<std::size_t>(atlas.width)) + 0.5);
    const glm::dvec3 expected = affine(surface_map(atlas, mesh, p).world(centre));
    const glm::vec3 got = pixel(image, t);
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(got[c], expected[c], 1e-5 * std::max(1.0, std::abs(expected[c])))
          << "texel " << t << " patch " << p << " channel " << c;
  }
}

TEST(BakeSmooth, HandComputedBilinearOnATwoSquareGrid) {
  // Two unit squares side by side in z = 0; vertex values with a ridge down the middle (not
  // affine, so each square interpolates its own corners):
  //   (0,1)=2  (1,1)=8  (2,1)=2
  //   (0,0)=0  (1,0)=4  (2,0)=0
  scene::PatchMesh mesh;
  mesh.patch_size = 1.0;
  add_grid(mesh, 2, 1, {0, 0, 0}, {2, 0, 0}, {0, 1, 0});
  const double v[6] = {0, 4, 0, 2, 8, 2};  // grid order: row y = 0, then y = 1
  LightmapValues values;
  for (int i = 0; i < 6; ++i) values.per_vertex.push_back({v[i], 0.0, 1.0});
  const Atlas atlas = build_atlas(mesh);
  const image::LinearImage image = bake_lightmap(atlas, mesh, values);
  const SurfaceMap map = surface_map(atlas, mesh, 0);
  // At 4 texels per unit the squares' corners lie on texel edges, so texel centres sit at
  // (k + ½)/4 in the plane.
  struct Point {
    double x, y, value;
  };
  const Point points[] = {
      // left square, s = t = 1/8: 1/8·7/8·4 + 1/8·1/8·8 + 7/8·1/8·2
      {0.125, 0.125, 0.4375 + 0.125 + 0.21875},
      // right square, s = 3/8, t = 5/8: 5/8·3/8·4 + 3/8·5/8·2 + 5/8·5/8·8
      {1.375, 0.625, 0.9375 + 0.46875 + 3.125},
      // next to the ridge, s = 7/8, t = 7/8 of the left square: 1/8·1/8·0 + 7/8·1/8·4 + 7/8·7/8·8 + 1/8·7/8·2
      {0.875, 0.875, 0.4375 + 6.125 + 0.21875},
  };
  for (const Point& point : points) {
    const glm::dvec2 texel = map.texel({point.x, point.y, 0.0});
    const int x = static_cast<int>(std::floor(texel.x)), y = static_cast<int>(std::floor(texel.y));
    ASSERT_NEAR(texel.x - x, 0.5, 1e-9) << "not a texel centre";
    ASSERT_NEAR(texel.y - y, 0.5, 1e-9) << "not a texel centre";
    EXPECT_NEAR(image.at(x, y).x, point.value, 1e-6) << "at (" << point.x << ", " << point.y << ")";
  }
}

TEST(BakeDilation, GutterTexelsRepeatTheNearestTexelOfTheirOwnChart) {
  const scene::PatchMesh mesh = mixed_mesh();
  const Atlas atlas = build_atlas(mesh);
  const image::LinearImage image = bake_lightmap(atlas, mesh, distinct_patch_values(mesh), Shading::flat);
  std::vector<bool> in_cell(atlas.texel_patch.size(), false);
  for (const Chart& chart : atlas.charts) {
    std::vector<std::size_t> covered;
    for (int y = chart.cell.y; y < chart.cell.y + chart.cell.height; ++y)
      for (int x = chart.cell.x; x < chart.cell.x + chart.cell.width; ++x) {
        const std::size_t t = static_cast<std::size_t>(y * atlas.width + x);
        in_cell[t] = true;
        const int p = atlas.texel_patch[t];
        if (p >= 0) {
          EXPECT_EQ(mesh.patches[static_cast<std::size_t>(p)].surface, chart.surface);
          covered.push_back(t);
        }
      }
    ASSERT_FALSE(covered.empty());
    int filled = 0;
    for (int y = chart.cell.y; y < chart.cell.y + chart.cell.height; ++y)
      for (int x = chart.cell.x; x < chart.cell.x + chart.cell.width; ++x) {
        const std::size_t t = static_cast<std::size_t>(y * atlas.width + x);
        if (atlas.texel_patch[t] >= 0) continue;
        // Brute force: the nearest covered texels of this chart; the value must be one of theirs.
        long long best = std::numeric_limits<long long>::max();
        for (std::size_t c : covered) {
          const long long dx = static_cast<long long>(c % static_cast<std::size_t>(atlas.width)) - x,
                          dy = static_cast<long long>(c / static_cast<std::size_t>(atlas.width)) - y;
          best = std::min(best, dx * dx + dy * dy);
        }
        bool matches = false;
        for (std::size_t c : covered) {
          const long long dx = static_cast<long long>(c % static_cast<std::size_t>(atlas.width)) - x,
                          dy = static_cast<long long>(c / static_cast<std::size_t>(atlas.width)) - y;
          if (dx * dx + dy * dy == best && pixel(image, c) == image.at(x, y)) matches = true;
        }
        EXPECT_TRUE(matches) << "texel " << x << ", " << y << " of surface " << chart.surface;
        ++filled;
      }
    EXPECT_GT(filled, 0);
  }
  // Outside every cell: black.
  for (std::size_t t = 0; t < in_cell.size(); ++t)
    if (!in_cell[t]) {
      EXPECT_EQ(pixel(image, t), glm::vec3(0.0f)) << "texel " << t;
    }
}

TEST(BakeSmooth, BilinearSamplingInsideAPatchReadsOnlyItsOwnSurface) {
  // With per-surface constant values, a bilinear sample anywhere in a surface returns exactly
  // that constant: no background, no neighbour.
  const scene::PatchMesh mesh = mixed_mesh();
  const Atlas atlas = build_atlas(mesh);
  LightmapValues values;
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) values.per_vertex.push_back(glm::dvec3(1.0 + mesh.vertex_surface[v]));
  const image::LinearImage image = bake_lightmap(atlas, mesh, values);
  for (int p = 0; p < static_cast<int>(mesh.patches.size()); ++p) {
    const auto c = texel_corners(atlas, mesh, p);
    const float expected = 1.0f + static_cast<float>(mesh.patches[static_cast<std::size_t>(p)].surface);
    for (double s : {0.0, 0.3, 1.0})
      for (double t : {0.0, 0.6, 1.0}) {
        const glm::dvec2 q = c.size() == 4 ? (1 - s) * (1 - t) * c[0] + s * (1 - t) * c[1] + s * t * c[2] + (1 - s) * t * c[3]
                                           : (1 - s) * c[0] + s * (1 - t) * c[1] + s * t * c[2];
        const int x0 = static_cast<int>(std::floor(q.x - 0.5)), y0 = static_cast<int>(std::floor(q.y - 0.5));
        const double fx = q.x - 0.5 - x0, fy = q.y - 0.5 - y0;
        const auto texel = [&](int x, int y) { return static_cast<double>(image.at(x, y).x); };
        const double sample = (1 - fx) * (1 - fy) * texel(x0, y0) + fx * (1 - fy) * texel(x0 + 1, y0) +
                              (1 - fx) * fy * texel(x0, y0 + 1) + fx * fy * texel(x0 + 1, y0 + 1);
        EXPECT_NEAR(sample, expected, 1e-6) << "patch " << p << " at " << q.x << ", " << q.y;
      }
  }
  EXPECT_TRUE(bilinear_leaks(atlas, mesh, 100).empty()) << first_lines(bilinear_leaks(atlas, mesh, 100));
}

TEST(Bake, RefusesValuesOfTheWrongSize) {
  const scene::PatchMesh mesh = mixed_mesh();
  const Atlas atlas = build_atlas(mesh);
  LightmapValues values;
  values.per_patch.resize(mesh.patches.size());
  EXPECT_THROW(bake_lightmap(atlas, mesh, values, Shading::smooth), std::invalid_argument);
  EXPECT_NO_THROW(bake_lightmap(atlas, mesh, values, Shading::flat));
  values.per_patch.pop_back();
  EXPECT_THROW(bake_lightmap(atlas, mesh, values, Shading::flat), std::invalid_argument);
}

}  // namespace
}  // namespace radbake::lightmap
