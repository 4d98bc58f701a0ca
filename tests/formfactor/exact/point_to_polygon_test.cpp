// The differential-area kernel: Howell's element-to-disk and element-to-rectangle values, the
// clipping of perpendicular neighbours, the physically-zero configurations, and an independent
// area quadrature for random placements.
#include "formfactor/exact/point_to_polygon.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include <glm/geometric.hpp>

#include "formfactor/exact/gauss_legendre.h"
#include "formfactor/exact/howell.h"
#include "formfactor/exact/polygon_plane.h"
#include "test_shapes.h"

namespace radbake::formfactor::exact {
namespace {

using testing::parallelogram;
using testing::Polygon;

// The unit square in z = 0, facing +z.
const Polygon kSquare = parallelogram({0, 0, 0}, {1, 0, 0}, {0, 1, 0});
const glm::dvec3 kDown{0, 0, -1};

TEST(PointToPolygon, ElementUnderACornerMatchesHowell) {
  for (double c : {0.1, 1.0, 3.0}) {
    const Polygon rect = parallelogram({0, 0, 0}, {2, 0, 0}, {0, 0.5, 0});
    EXPECT_NEAR(point_to_polygon({0, 0, c}, kDown, rect), howell::element_to_parallel_rectangle_corner(2, 0.5, c), 1e-14) << c;
  }
}

TEST(PointToPolygon, RegularPolygonsConvergeToTheCoaxialDisk) {
  // R = 1, h = 2: R²/(R² + h²) = 0.2. The inscribed N-gon's deficit falls like 1/N².
  const double exact = howell::element_to_coaxial_disk(1, 2);
  EXPECT_DOUBLE_EQ(exact, 0.2);
  double previous = std::numeric_limits<double>::infinity();
  for (int n : {8, 16, 32, 64, 128, 256, 1024}) {
    const Polygon disk = testing::regular_polygon({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 1.0, n);
    const double error = std::fabs(point_to_polygon({0, 0, 2}, kDown, disk) - exact);
    EXPECT_LT(error, previous) << n;
    previous = error;
  }
  EXPECT_LT(previous, 1e-5);
}

TEST(PointToPolygon, PartBehindTheTangentPlaneIsClippedAway) {
  // A point on the floor (y = 0, facing +y) in front of a wall x = 0 facing +x that reaches from
  // y = −1 to y = 1: only the half above the floor is seen.
  const Polygon wall = parallelogram({0, -1, 0}, {0, 2, 0}, {0, 0, 1});
  const Polygon upper = parallelogram({0, 0, 0}, {0, 1, 0}, {0, 0, 1});
  ASSERT_GT(newell_normal(wall).x, 0.0);
  const glm::dvec3 p{0.3, 0, 0.4}, up{0, 1, 0};
  const double clipped = point_to_polygon(p, up, wall);
  EXPECT_NEAR(clipped, point_to_polygon(p, up, upper), 1e-15);
  EXPECT_GT(clipped, 0.05);
  // The same value from the prepared polygon, clipping into the caller's scratch buffer.
  std::vector<glm::dvec3> scratch;
  EXPECT_EQ(point_to_polygon(p, up, PreparedPolygon(wall), scratch), clipped);
}

TEST(PointToPolygon, PhysicallyZeroConfigurationsGiveExactlyZero) {
  // Behind the polygon (it shows its back).
  EXPECT_EQ(point_to_polygon({0.5, 0.5, -1}, {0, 0, 1}, kSquare), 0.0);
  // In its plane, outside it, facing it; on an edge; at a vertex; inside it.
  EXPECT_EQ(point_to_polygon({2, 0.5, 0}, {-1, 0, 0}, kSquare), 0.0);
  EXPECT_EQ(point_to_polygon({1, 0.5, 0}, {-1, 0, 1}, kSquare), 0.0);
  EXPECT_EQ(point_to_polygon({1, 1, 0}, {0, 0, 1}, kSquare), 0.0);
  EXPECT_EQ(point_to_polygon({0.5, 0.5, 0}, {0, 0, 1}, kSquare), 0.0);
  // In front of the polygon but wholly behind the point's tangent plane (the point faces away).
  EXPECT_EQ(point_to_polygon({0.5, 0.5, 1}, {0, 0, 1}, kSquare), 0.0);
  const Polygon tilted = {{0, 0, 1}, {1, 0, 1}, {1, 1, 1.5}};  // faces (0, −½, 1)
  EXPECT_EQ(point_to_polygon({0.5, 0.2, 3}, {0, 0, 1}, tilted), 0.0);
  // Touching the tangent plane along an edge only.
  EXPECT_EQ(point_to_polygon({0.5, 0.5, 1}, {0, 0, 1}, Polygon{{0, 0, 1}, {1, 0, 1}, {1, 1, 0}}), 0.0);
}

TEST(PointToPolygon, ApproachingThePolygonGivesTheFrontSideLimits) {
  // Just above its middle, facing it: the whole hemisphere.
  EXPECT_NEAR(point_to_polygon({0.5, 0.5, 1e-9}, kDown, kSquare), 1.0, 1e-8);
  // Just above the middle of an edge of a large square, facing it: half the hemisphere.
  const Polygon large = parallelogram({-1e4, -1e4, 0}, {2e4, 0, 0}, {0, 1e4, 0});  // y ∈ [−1e4, 0]
  EXPECT_NEAR(point_to_polygon({0, 0, 1e-3}, kDown, large), 0.5, 1e-6);
}

// ∫_A cos θ_p cos θ_A / (π r²) dA by tensor Gauss–Legendre over a parallelogram (smooth for a point
// well away from it): an independent check of the contour formula.
double area_quadrature(const glm::dvec3& p, const glm::dvec3& n, const glm::dvec3& o, const glm::dvec3& u, const glm::dvec3& v) {
  const GaussLegendreRule rule = gauss_legendre(40);
  const glm::dvec3 normal = glm::normalize(glm::cross(u, v));
  const double jacobian = glm::length(glm::cross(u, v)) / 4.0;
  double sum = 0.0;
  for (std::size_t a = 0; a < rule.node.size(); ++a)
    for (std::size_t b = 0; b < rule.node.size(); ++b) {
      const glm::dvec3 x = o + (rule.node[a] + 1) / 2 * u + (rule.node[b] + 1) / 2 * v;
      const glm::dvec3 r = x - p;
      const double r2 = glm::dot(r, r);
      const double cos_p = std::max(0.0, glm::dot(n, r)), cos_a = std::max(0.0, -glm::dot(normal, r));
      sum += rule.weight[a] * rule.weight[b] * cos_p * cos_a / (std::numbers::pi * r2 * r2);
    }
  return sum * jacobian;
}

TEST(PointToPolygon, MatchesAreaQuadratureForRandomPlacements) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> coord(-1.0, 1.0);
  int checked = 0;
  for (int trial = 0; trial < 40; ++trial) {
    // Braces, so that the draws are sequenced left to right.
    const glm::dvec3 o{coord(rng), coord(rng), coord(rng)}, u{coord(rng), coord(rng), coord(rng)},
        v{coord(rng), coord(rng), coord(rng)};
    const glm::dvec3 p = o + 0.5 * (u + v) + 3.0 * glm::normalize(glm::cross(u, v)) +
                         glm::dvec3{coord(rng), coord(rng), coord(rng)};
    // A normal with the polygon wholly in front (the quadrature cannot follow a clip line).
    const glm::dvec3 n = glm::normalize(o + 0.5 * (u + v) - p + 0.3 * glm::dvec3{coord(rng), coord(rng), coord(rng)});
    const Polygon poly = parallelogram(o, u, v);
    bool in_front = true;
    for (const glm::dvec3& x : poly) in_front &= glm::dot(n, x - p) > 0;
    if (!in_front || glm::length(glm::cross(u, v)) < 0.05) continue;
    EXPECT_NEAR(point_to_polygon(p, n, poly), area_quadrature(p, n, o, u, v), 1e-12) << trial;
    ++checked;
  }
  EXPECT_GT(checked, 15);
}

}  // namespace
}  // namespace radbake::formfactor::exact
