// The quad grid alone: counts per edge, classes of opposite edges, shared edge points.
#include <gtest/gtest.h>

#include <glm/glm.hpp>

#include "scene/polygon.h"
#include "scene/quad_grid.h"

namespace radbake::scene {
namespace {

double total_area(const QuadGrid& g) {
  double area = 0.0;
  for (const auto& q : g.quads) {
    area += polygon_area({g.positions[static_cast<std::size_t>(q[0])], g.positions[static_cast<std::size_t>(q[1])],
                          g.positions[static_cast<std::size_t>(q[2])], g.positions[static_cast<std::size_t>(q[3])]});
  }
  return area;
}

TEST(QuadGrid, PiecesPerEdgeRoundUpButNotForExactMultiples) {
  EXPECT_EQ(pieces_for(559.2, 559.2 / 16), 16);  // 559.2 / (559.2 / 16) is 16.000000000000004 in doubles
  EXPECT_EQ(pieces_for(1.0, 0.3), 4);
  EXPECT_EQ(pieces_for(0.1, 0.3), 1);
  EXPECT_EQ(pieces_for(3.0, 1.0), 3);
}

TEST(QuadGrid, RectangleBecomesCeilTimesCeilQuads) {
  const std::vector<glm::dvec3> corners{{0, 0, 0}, {3, 0, 0}, {3, 2, 0}, {0, 2, 0}};
  for (const auto& [size, count] :
       std::vector<std::pair<double, std::size_t>>{{1.0, 6}, {0.5, 24}, {0.7, 15}, {2.5, 2}, {10.0, 1}}) {
    const QuadGrid g = grid_quads(corners, {{0, 1, 2, 3}}, size);
    EXPECT_EQ(g.quads.size(), count) << size;
    EXPECT_NEAR(total_area(g), 6.0, 1e-12);
    const int n = pieces_for(3.0, size), m = pieces_for(2.0, size);
    EXPECT_EQ(g.positions.size(), static_cast<std::size_t>((n + 1) * (m + 1)));  // every point shared
  }
}

TEST(QuadGrid, TrapezoidCellsAreConvexAndPlanar) {
  // The measured Cornell floor: 552.8 wide at the front, 549.6 at the back.
  const std::vector<glm::dvec3> corners{{552.8, 0, 0}, {0, 0, 0}, {0, 0, 559.2}, {549.6, 0, 559.2}};
  const QuadGrid g = grid_quads(corners, {{0, 1, 2, 3}}, 559.2 / 16);
  ASSERT_EQ(g.quads.size(), 256u);
  for (const auto& q : g.quads) {
    std::vector<glm::dvec3> p;
    for (int v : q) p.push_back(g.positions[static_cast<std::size_t>(v)]);
    EXPECT_EQ(plane_deviation(p, {0, 1, 0}), 0.0);
    EXPECT_TRUE(is_strictly_convex(PlaneFrame::from(p[0], {0, 1, 0}).project(p)));
  }
  EXPECT_NEAR(total_area(g), (552.8 + 549.6) / 2 * 559.2, 1e-12 * 3e5);
}

TEST(QuadGrid, CountsPropagateAcrossAStripOfQuads) {
  // A unit square beside a 3 × 1 rectangle, sharing the edge x = 1: that edge and both far edges
  // are one class (2 pieces at 0.5), while each quad's own width keeps its count (2 and 6).
  const std::vector<glm::dvec3> corners{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {4, 0, 0}, {4, 1, 0}};
  const QuadGrid g = grid_quads(corners, {{0, 1, 2, 3}, {1, 4, 5, 2}}, 0.5);
  EXPECT_EQ(g.quads.size(), 2u * 2u + 6u * 2u);
  // Shared points: 3 rows of (3 + 6) points with the column x = 1 counted once.
  EXPECT_EQ(g.positions.size(), 3u * (3u + 7u - 1u));
  EXPECT_NEAR(total_area(g), 4.0, 1e-12);
}

}  // namespace
}  // namespace radbake::scene
