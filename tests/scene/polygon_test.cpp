// Planar polygon geometry the policies and the mesher rely on.
#include <gtest/gtest.h>

#include <glm/glm.hpp>

#include "scene/polygon.h"

namespace radbake::scene {
namespace {

TEST(Polygon, NewellAreaNormalAndCentroid) {
  const std::vector<glm::dvec3> square{{0, 0, 5}, {2, 0, 5}, {2, 2, 5}, {0, 2, 5}};
  EXPECT_DOUBLE_EQ(polygon_area(square), 4.0);
  EXPECT_EQ(glm::normalize(newell_normal(square)), glm::dvec3(0, 0, 1));
  EXPECT_EQ(polygon_centroid(square), glm::dvec3(1, 1, 5));
  // The area centroid of an L, not its vertex mean.
  const std::vector<glm::dvec3> l{{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}, {1, 2, 0}, {0, 2, 0}};
  const glm::dvec3 c = polygon_centroid(l);
  EXPECT_NEAR(c.x, 5.0 / 6.0, 1e-15);
  EXPECT_NEAR(c.y, 5.0 / 6.0, 1e-15);
}

TEST(Polygon, PlaneDeviationOfATwistedQuad) {
  const std::vector<glm::dvec3> quad{{0, 0, 0}, {1, 0, 0}, {1, 1, 0.2}, {0, 1, 0}};
  EXPECT_NEAR(plane_deviation(quad, glm::normalize(newell_normal(quad))), 0.05 * glm::normalize(newell_normal(quad)).z, 1e-12);
}

TEST(Polygon, SimpleAndConvex) {
  const std::vector<glm::dvec2> square{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  EXPECT_TRUE(is_simple(square));
  EXPECT_TRUE(is_strictly_convex(square));
  EXPECT_FALSE(is_simple({{0, 0}, {1, 1}, {1, 0}, {0, 1}}));                   // bow tie
  EXPECT_FALSE(is_strictly_convex({{0, 0}, {1, 0}, {2, 0}, {2, 1}, {0, 1}}));  // a collinear corner
  EXPECT_FALSE(is_strictly_convex({{0, 0}, {2, 0}, {1, 0.5}, {2, 2}, {0, 2}}));
}

TEST(Polygon, TriangulationUsesEveryVertexAndKeepsTheArea) {
  // An L with a vertex in the middle of its bottom edge: it must not become a T-junction.
  const std::vector<glm::dvec2> l{{0, 0}, {1, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  const auto triangles = triangulate(l);
  ASSERT_EQ(triangles.size(), l.size() - 2);
  double area = 0.0;
  std::vector<int> used(l.size(), 0);
  for (const auto& t : triangles) {
    area += signed_area(
        {l[static_cast<std::size_t>(t[0])], l[static_cast<std::size_t>(t[1])], l[static_cast<std::size_t>(t[2])]});
    for (int v : t) ++used[static_cast<std::size_t>(v)];
  }
  EXPECT_DOUBLE_EQ(area, 3.0);
  for (int u : used) EXPECT_GT(u, 0);
}

TEST(Polygon, TriangleOverlap) {
  EXPECT_DOUBLE_EQ(triangle_overlap_area({{{0, 0}, {2, 0}, {0, 2}}}, {{{0, 0}, {1, 0}, {0, 1}}}), 0.5);
  EXPECT_DOUBLE_EQ(triangle_overlap_area({{{0, 0}, {1, 0}, {0, 1}}}, {{{1, 0}, {2, 0}, {1, 1}}}), 0.0);  // touching
}

TEST(Polygon, PointInsideSegment) {
  EXPECT_DOUBLE_EQ(*point_inside_segment({1, 0, 0}, {0, 0, 0}, {4, 0, 0}, 1e-9), 0.25);
  EXPECT_FALSE(point_inside_segment({0, 0, 0}, {0, 0, 0}, {4, 0, 0}, 1e-9));  // an end
  EXPECT_FALSE(point_inside_segment({1, 0.1, 0}, {0, 0, 0}, {4, 0, 0}, 1e-9));
  EXPECT_FALSE(point_inside_segment({5, 0, 0}, {0, 0, 0}, {4, 0, 0}, 1e-9));
}

}  // namespace
}  // namespace radbake::scene
