// The area-to-area kernel against Howell: opposed and perpendicular squares, unequal rectangles,
// coaxial disks as polygons, a cube's faces; and the properties every exact factor has: reciprocity,
// additivity, zero for coplanar or back-facing pairs, clipping of parts behind the other's plane.
#include "formfactor/exact/polygon_to_polygon.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>

#include <glm/geometric.hpp>

#include "formfactor/exact/gauss_legendre.h"
#include "formfactor/exact/half_space_clip.h"
#include "formfactor/exact/howell.h"
#include "formfactor/exact/point_to_polygon.h"
#include "formfactor/exact/polygon_plane.h"
#include "test_shapes.h"

namespace radbake::formfactor::exact {
namespace {

using testing::parallelogram;
using testing::Polygon;

const glm::dvec3 kX{1, 0, 0}, kY{0, 1, 0}, kZ{0, 0, 1};

// The unit square in z = 0 facing +z, and an a×b rectangle at height c facing down onto it.
Polygon floor_square() { return parallelogram({0, 0, 0}, kX, kY); }
Polygon ceiling(double a, double b, double c) { return parallelogram({0, 0, c}, b * kY, a * kX); }

TEST(PolygonToPolygon, ParallelOpposedUnitSquaresMatchHowell) {
  const struct { double gap, value; } cases[] = {{1.0, 0.199824896}, {0.5, 0.415253284}, {2.0, 0.068589589}, {10.0, 0.003162057}};
  for (const auto& c : cases) {
    const double f = form_factor(floor_square(), ceiling(1, 1, c.gap));
    EXPECT_NEAR(f, c.value, 1e-9) << c.gap;
    EXPECT_NEAR(f, howell::parallel_opposed_rectangles(1, 1, c.gap), 1e-14) << c.gap;
  }
}

TEST(PolygonToPolygon, PerpendicularRectanglesSharingAnEdgeMatchHowell) {
  // Shared edge of length 1 along x; emitter of width w on the floor, receiver of width h on the
  // wall y = 0 facing +y.
  const struct { double w, h, value; } cases[] = {{1, 1, 0.200043776}, {1, 2, 0.232852603}, {2, 1, 0.116426301}};
  for (const auto& c : cases) {
    const Polygon emitter = parallelogram({0, 0, 0}, kX, c.w * kY);
    const Polygon receiver = parallelogram({0, 0, 0}, c.h * kZ, kX);
    ASSERT_GT(newell_normal(receiver).y, 0.0);
    EXPECT_NEAR(form_factor(emitter, receiver), c.value, 1e-9) << c.w << " " << c.h;
    EXPECT_NEAR(form_factor(emitter, receiver), howell::perpendicular_rectangles_shared_edge(1, c.w, c.h), 1e-14);
  }
}

TEST(PolygonToPolygon, RigidMotionsChangeNothing) {
  std::mt19937_64 rng(3);
  const Polygon a = parallelogram({0, 0, 0}, kX, 2.0 * kY), b = parallelogram({0.3, -0.2, 0}, 1.5 * kZ, 1.2 * kX);
  const double f = form_factor(a, b);
  for (int trial = 0; trial < 10; ++trial) {
    const glm::dmat3 r = testing::random_rotation(rng);
    const glm::dvec3 shift(100.0 * trial, -50.0, 7.0);
    EXPECT_NEAR(form_factor(testing::moved(a, r, shift), testing::moved(b, r, shift)), f, 1e-12) << trial;
  }
}

// ∫_i F(dA_x → j) dA_x by Gauss–Legendre over the fan triangles of i (Duffy-collapsed squares), the
// inner factor from the point-to-polygon kernel: an independent route to A_i F_ij, smooth (so
// spectrally accurate) when the polygons are apart.
double area_integral_of_point_factor(const Polygon& i, const Polygon& j, int order = 24) {
  const GaussLegendreRule rule = gauss_legendre(order);
  const glm::dvec3 n = glm::normalize(newell_normal(i));
  double sum = 0.0;
  for (const Polygon& t : testing::fan_triangles(i)) {
    const double area2 = glm::length(glm::cross(t[1] - t[0], t[2] - t[0]));
    for (std::size_t a = 0; a < rule.node.size(); ++a)
      for (std::size_t b = 0; b < rule.node.size(); ++b) {
        const double x = (rule.node[a] + 1) / 2, y = (rule.node[b] + 1) / 2;
        const glm::dvec3 point = t[0] + x * (t[1] - t[0]) + x * y * (t[2] - t[1]);
        sum += rule.weight[a] * rule.weight[b] / 4 * x * area2 * point_to_polygon(point, n, j);
      }
  }
  return sum;
}

TEST(PolygonToPolygon, SkewEdgesConvergeAsTheOrderRises) {
  // The ceiling square turned 30° about the vertical axis: no edge of one is parallel or
  // perpendicular to an edge of the other, so every term goes through the quadrature.
  const Polygon floor = floor_square();
  const Polygon top = testing::moved(ceiling(1, 1, 0), testing::rotation(kZ, std::numbers::pi / 6), {0.1, -0.2, 1});
  const double reference = area_integral_of_point_factor(floor, top, 40);
  double previous = std::numeric_limits<double>::infinity();
  for (int order : {1, 2, 3, 4, 6}) {
    const double error = std::fabs(area_form_factor(floor, top, {.order = order}) - reference);
    EXPECT_LT(error, previous) << order;
    previous = error;
  }
  EXPECT_LT(std::fabs(area_form_factor(floor, top) - reference), 1e-12);
}

TEST(PolygonToPolygon, TouchingSkewEdgesConvergeAsTheOrderRises) {
  // A square hinged to the floor square along their shared edge at 60°, and a triangle of the floor
  // against it: the shared edge has its closed form, every other pair meets at a vertex at an angle
  // and is graded toward it. The reference is the same kernel far past convergence.
  const Polygon triangle = {{0, 0, 0}, {1, 0, 0}, {0.3, 0.8, 0}};
  const double angle = std::numbers::pi / 3;  // between the two surfaces
  const glm::dvec3 up(0, std::cos(angle), std::sin(angle));
  const Polygon hinged = parallelogram({0, 0, 0}, up, kX);
  // The hinged square leans over the triangle, facing it (normal (0, sin 60°, −cos 60°)).
  ASSERT_EQ(plane_side(triangle, polygon_plane(hinged), 1e-12), PlaneSide::in_front);
  ASSERT_EQ(plane_side(hinged, polygon_plane(triangle), 1e-12), PlaneSide::in_front);
  const double reference = area_form_factor(triangle, hinged, {.order = 40, .min_ellipse = 8.0, .max_pieces = 256});
  ASSERT_GT(reference, 0.1);
  double previous = std::numeric_limits<double>::infinity();
  for (int order : {1, 2, 3, 4, 6, 8}) {
    const double error = std::fabs(area_form_factor(triangle, hinged, {.order = order}) - reference);
    EXPECT_LT(error, previous) << order;
    previous = error;
  }
  EXPECT_LT(previous, 1e-11);
}

TEST(PolygonToPolygon, RegularPolygonsConvergeToCoaxialDisks) {
  // Equal-area regular N-gons, rotated against each other by half a sector so that no edges are
  // parallel: the error against Howell's disk value must fall as N grows.
  const struct { double h, value; } cases[] = {{1.0, 0.381966011}, {3.0, 0.091673087}};
  for (const auto& c : cases) {
    ASSERT_NEAR(howell::coaxial_disks(1, 1, c.h), c.value, 1e-9);
    double previous = std::numeric_limits<double>::infinity();
    for (int n : {8, 16, 32, 64, 128}) {
      const double r = testing::equal_area_circumradius(1.0, n);
      const Polygon lower = testing::regular_polygon({0, 0, 0}, kX, kY, r, n);
      const double half = std::numbers::pi / n;
      const glm::dvec3 u(std::cos(half), std::sin(half), 0), v(-std::sin(half), std::cos(half), 0);
      const Polygon upper = testing::regular_polygon({0, 0, c.h}, v, u, r, n);  // faces −z
      const double error = std::fabs(form_factor(lower, upper) - howell::coaxial_disks(1, 1, c.h));
      EXPECT_LT(error, previous) << "h " << c.h << " n " << n;
      previous = error;
    }
    EXPECT_LT(previous, 1e-8) << c.h;  // equal-area polygons converge like 1/N⁴
  }
}

// Random convex polygons: quads and triangles with random size, orientation and position.
Polygon random_polygon(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> size(0.2, 1.5), coord(-2.0, 2.0);
  std::uniform_int_distribution<int> sides(3, 6);
  // One draw per statement: argument evaluation order differs between compilers.
  const double stretch = size(rng), radius = size(rng);
  const int n = sides(rng);
  const Polygon flat = testing::regular_polygon({0, 0, 0}, kX, stretch * kY, radius, n);
  const glm::dmat3 turn = testing::random_rotation(rng);
  const glm::dvec3 shift{coord(rng), coord(rng), coord(rng)};
  return testing::moved(flat, turn, shift);
}

TEST(PolygonToPolygon, ReciprocityHoldsForRandomPairs) {
  std::mt19937_64 rng(17);
  int nonzero = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const Polygon i = random_polygon(rng);
    const Polygon j = random_polygon(rng);
    const double ai_fij = polygon_area(i) * form_factor(i, j);
    const double aj_fji = polygon_area(j) * form_factor(j, i);
    EXPECT_NEAR(ai_fij, aj_fji, 1e-12 * std::fabs(ai_fij)) << trial;
    EXPECT_EQ(area_form_factor(i, j), area_form_factor(j, i)) << trial;
    nonzero += ai_fij > 0;
  }
  EXPECT_GT(nonzero, 40);
}

TEST(PolygonToPolygon, MatchesTheAreaIntegralOfThePointKernelWhenSeparated) {
  std::mt19937_64 rng(23);
  int checked = 0;
  for (int trial = 0; trial < 400 && checked < 15; ++trial) {
    const Polygon i = random_polygon(rng);
    const Polygon j = random_polygon(rng);
    // Well separated and each wholly in front of the other (the point kernel is then smooth over i).
    const Plane pi = polygon_plane(i), pj = polygon_plane(j);
    if (plane_side(i, pj, 0.0) != PlaneSide::in_front || plane_side(j, pi, 0.0) != PlaneSide::in_front) continue;
    if (glm::length(vertex_centroid(i) - vertex_centroid(j)) < 2.5) continue;
    const double reference = area_integral_of_point_factor(i, j);
    EXPECT_NEAR(area_form_factor(i, j), reference, 1e-9 * reference) << trial;
    ++checked;
  }
  EXPECT_EQ(checked, 15);
}

// The inside of the unit cube, one polygon per face, each facing inward.
std::vector<Polygon> cube_faces() {
  return {parallelogram({0, 0, 0}, kY, kZ), parallelogram({1, 0, 0}, kZ, kY),   // x = 0, x = 1
          parallelogram({0, 0, 0}, kZ, kX), parallelogram({0, 1, 0}, kX, kZ),   // y = 0, y = 1
          parallelogram({0, 0, 0}, kX, kY), parallelogram({0, 0, 1}, kY, kX)};  // z = 0, z = 1
}

TEST(PolygonToPolygon, ACubesFacesHaveHowellsFactorsAndRowsSumToOne) {
  const std::vector<Polygon> faces = cube_faces();
  for (std::size_t i = 0; i < faces.size(); ++i) {
    double row = 0.0;
    for (std::size_t j = 0; j < faces.size(); ++j) {
      const double f = form_factor(faces[i], faces[j]);
      row += f;
      if (i == j) EXPECT_EQ(f, 0.0);
      else if (i / 2 == j / 2) EXPECT_NEAR(f, 0.199824896, 1e-9) << i << " " << j;
      else EXPECT_NEAR(f, 0.200043776, 1e-9) << i << " " << j;
    }
    EXPECT_NEAR(row, 1.0, 1e-9) << i;
  }
}

TEST(PolygonToPolygon, SubPatchesAddUpToTheWholeFace) {
  // A 4×4 grid on the floor of the cube to the whole ceiling and to a whole side wall (the wall case
  // has collinear partial overlaps along the shared edge).
  const std::vector<Polygon> faces = cube_faces();
  for (std::size_t receiver : {5u, 0u}) {
    double sum = 0.0;
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b) {
        const Polygon cell = parallelogram({a / 4.0, b / 4.0, 0}, kX / 4.0, kY / 4.0);
        sum += area_form_factor(cell, faces[receiver]);
      }
    EXPECT_NEAR(sum, area_form_factor(faces[4], faces[receiver]), 1e-12) << receiver;
  }
}

TEST(PolygonToPolygon, CoplanarAndBackFacingPairsExchangeNothing) {
  const Polygon a = floor_square();
  EXPECT_EQ(form_factor(a, parallelogram({2, 0, 0}, kX, kY)), 0.0);      // coplanar, apart
  EXPECT_EQ(form_factor(a, parallelogram({0.5, 0.5, 0}, kX, kY)), 0.0);  // coplanar, overlapping
  EXPECT_EQ(form_factor(a, a), 0.0);                                     // itself
  EXPECT_EQ(form_factor(a, parallelogram({0, 0, 1}, kX, kY)), 0.0);      // above, facing up: its back
  EXPECT_EQ(form_factor(a, parallelogram({0, 0, -1}, kY, kX)), 0.0);     // below, facing it: a's back
  EXPECT_EQ(form_factor(a, parallelogram({0, 0, 0}, kX, kZ)), 0.0);      // a wall facing away
}

TEST(PolygonToPolygon, PartsBehindTheOtherPlaneAreClippedFirst) {
  // A floor x ∈ [−1, 1] and a wall x = 0 facing +x reaching from y = −1 to y = 1: only the floor's
  // x > 0 half sees the wall's upper half (the unclipped contour integral would be wrong here).
  const Polygon floor = parallelogram({-1, 0, 0}, kZ, 2.0 * kX);  // y = 0 facing +y
  const Polygon wall = parallelogram({0, -1, 0}, 2.0 * kY, kZ);   // x = 0 facing +x
  ASSERT_GT(newell_normal(floor).y, 0.0);
  ASSERT_GT(newell_normal(wall).x, 0.0);
  EXPECT_NEAR(area_form_factor(floor, wall), howell::perpendicular_rectangles_shared_edge(1, 1, 1), 1e-14);

  // A square leaning at 45° through the floor's plane along the line x = ½, facing −x and up, beside
  // the floor square (y ∈ [1.5, 2.3]) so that the clipped parts do not touch: each straddles the
  // other's plane. Reference: the point kernel (which clips the receiver at each point's tangent
  // plane) integrated over the part of the floor in front of the receiver, where it is smooth.
  const Polygon emitter = floor_square();
  const glm::dvec3 lean = glm::normalize(glm::dvec3(1, 0, 1));
  const Polygon receiver = parallelogram(glm::dvec3(0.5, 1.5, 0) - 0.4 * lean, 1.4 * lean, 0.8 * kY);
  const Plane plane_e = polygon_plane(emitter), plane_r = polygon_plane(receiver);
  ASSERT_GT(glm::dot(plane_r.normal, glm::dvec3(-1, 0, 1)), 0.0);
  ASSERT_EQ(plane_side(receiver, plane_e, 1e-12), PlaneSide::straddles);
  ASSERT_EQ(plane_side(emitter, plane_r, 1e-12), PlaneSide::straddles);
  std::vector<glm::dvec3> front_of_receiver;
  clip_to_front(emitter, plane_r, 1e-12, front_of_receiver);
  ASSERT_EQ(front_of_receiver.size(), 4u);
  const double reference = area_integral_of_point_factor(front_of_receiver, receiver, 32);
  EXPECT_NEAR(area_form_factor(emitter, receiver), reference, 1e-11 * reference);
  // Reciprocity through the clipped path too.
  EXPECT_EQ(area_form_factor(receiver, emitter), area_form_factor(emitter, receiver));
}

TEST(PolygonToPolygon, LargeCoordinatesAndMillimetresKeepTheirDigits) {
  // The unit-cube factors in millimetres, a kilometre from the origin.
  const glm::dvec3 far(1e6, -2e6, 5e5);
  const Polygon a = testing::moved(parallelogram({0, 0, 0}, 1000.0 * kX, 1000.0 * kY), glm::dmat3(1.0), far);
  const Polygon b = testing::moved(parallelogram({0, 0, 1000}, 1000.0 * kY, 1000.0 * kX), glm::dmat3(1.0), far);
  const Polygon c = testing::moved(parallelogram({0, 0, 0}, 1000.0 * kZ, 1000.0 * kX), glm::dmat3(1.0), far);
  EXPECT_NEAR(form_factor(a, b), howell::parallel_opposed_rectangles(1, 1, 1), 1e-10);
  EXPECT_NEAR(form_factor(a, c), howell::perpendicular_rectangles_shared_edge(1, 1, 1), 1e-10);
}

TEST(PolygonToPolygon, FewerThanThreeVerticesAreRefused) {
  const Polygon segment = {{0, 0, 0}, {1, 0, 0}};
  EXPECT_THROW(area_form_factor(segment, floor_square()), std::invalid_argument);
}

TEST(PolygonToPolygon, QuadratureOutsideItsRangesIsRefused) {
  const Polygon top = ceiling(1, 1, 1);
  EXPECT_THROW(area_form_factor(floor_square(), top, {.order = 0}), std::invalid_argument);
  EXPECT_THROW(area_form_factor(floor_square(), top, {.order = 65}), std::invalid_argument);
  EXPECT_THROW(area_form_factor(floor_square(), top, {.min_ellipse = 1.0}), std::invalid_argument);
}

}  // namespace
}  // namespace radbake::formfactor::exact
