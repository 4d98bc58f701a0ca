// Receiving elements (scene/elements.h): k × k per patch, their areas adding up to the patch's,
// and a mesh as conforming as the patches': every edge inside a surface shared by two elements.
#include "scene/elements.h"

#include <map>
#include <stdexcept>
#include <utility>

#include <gtest/gtest.h>

#include "scene/load_scene.h"
#include "scene/mesher.h"
#include "test_support.h"

namespace radbake::scene {
namespace {

PatchMesh cornell_patches() {
  const LoadResult r = load_scene(testing::project_scene("cornell-box.obj"));
  return mesh_scene(r.scene, {.patch_size = 140});
}

TEST(Elements, EachPatchBecomesKByKElementsWhoseAreasAddUpToIt) {
  const PatchMesh patches = cornell_patches();
  for (int k : {1, 2, 3}) {
    const ElementMesh e = subdivide_patches(patches, k);
    ASSERT_EQ(e.mesh.patches.size(), patches.patches.size() * static_cast<std::size_t>(k * k)) << k;
    std::vector<double> area(patches.patches.size(), 0.0);
    for (std::size_t i = 0; i < e.mesh.patches.size(); ++i) {
      const Patch& el = e.mesh.patches[i];
      const Patch& p = patches.patches[static_cast<std::size_t>(e.parent[i])];
      EXPECT_EQ(e.parent[i], static_cast<int>(i / static_cast<std::size_t>(k * k)));
      EXPECT_EQ(el.surface, p.surface);
      EXPECT_EQ(el.material, p.material);
      EXPECT_EQ(el.vertex_count, p.vertex_count);
      area[static_cast<std::size_t>(e.parent[i])] += el.area;
    }
    for (std::size_t p = 0; p < patches.patches.size(); ++p)
      EXPECT_NEAR(area[p], patches.patches[p].area, 1e-9 * patches.patches[p].area);
  }
}

// Conforming: within a surface an edge belongs to at most two elements, and the edges belonging
// to one only are the patch mesh's boundary edges cut in k (no T-junction between patches).
TEST(Elements, NeighbouringPatchesShareTheirEdgePoints) {
  const PatchMesh patches = cornell_patches();
  const auto edge_use = [](const PatchMesh& m) {
    std::map<std::pair<int, int>, int> use;
    for (const Patch& p : m.patches)
      for (int k = 0; k < p.vertex_count; ++k) {
        const int a = p.vertices[static_cast<std::size_t>(k)], b = p.vertices[static_cast<std::size_t>((k + 1) % p.vertex_count)];
        ++use[{std::min(a, b), std::max(a, b)}];
      }
    return use;
  };
  const auto boundary = [](const std::map<std::pair<int, int>, int>& use) {
    int n = 0;
    for (const auto& [edge, count] : use) {
      EXPECT_LE(count, 2);
      if (count == 1) ++n;
    }
    return n;
  };
  const int k = 3;
  const ElementMesh e = subdivide_patches(patches, k);
  EXPECT_EQ(boundary(edge_use(e.mesh)), k * boundary(edge_use(patches)));
  EXPECT_EQ(e.mesh.vertex_surface.size(), e.mesh.positions.size());
}

TEST(Elements, ATriangleBecomesKSquaredTriangles) {
  PatchMesh m;
  m.positions = {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}};
  m.vertex_surface = {0, 0, 0};
  Patch t;
  t.vertices = {0, 1, 2, -1};
  t.vertex_count = 3;
  t.area = 2;
  t.normal = {0, 0, 1};
  m.patches.push_back(t);
  const ElementMesh e = subdivide_patches(m, 4);
  ASSERT_EQ(e.mesh.patches.size(), 16u);
  double area = 0;
  for (const Patch& p : e.mesh.patches) {
    EXPECT_NEAR(p.area, 2.0 / 16, 1e-12);
    area += p.area;
  }
  EXPECT_NEAR(area, 2.0, 1e-12);
  EXPECT_EQ(e.mesh.positions.size(), 15u);  // (k+1)(k+2)/2 points of the barycentric grid
}

TEST(Elements, APerSideOutOfRangeIsRefusedByName) {
  const PatchMesh patches = cornell_patches();
  for (int k : {0, kMaxElementsPerSide + 1}) {
    try {
      subdivide_patches(patches, k);
      ADD_FAILURE() << k;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("elements per patch side"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace radbake::scene
