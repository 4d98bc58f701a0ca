// The hemicube against exact values. What it estimates is the factor from the emitter's centroid
// (a differential area) to the receiver, so each case checks two things: the hemicube against that
// point factor (the rasterisation error, what resolution controls), and how far that point factor
// is from Howell's area-to-area value (the centroid bias, what only subdivision removes).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "ff_test_scenes.h"
#include "formfactor/exact/howell.h"
#include "formfactor/exact/point_to_polygon.h"
#include "formfactor/hemicube/hemicube.h"

namespace radbake::formfactor {
namespace {

namespace howell = exact::howell;

double centroid_factor(const FormFactorScene& s, int i, int j) {
  const PatchPolygon& p = s.patches[static_cast<std::size_t>(i)];
  return exact::point_to_polygon(p.centroid, p.normal, s.patches[static_cast<std::size_t>(j)].vertices);
}

HemicubeOptions at(int resolution) {
  HemicubeOptions o;
  o.resolution = resolution;
  return o;
}

TEST(HemicubeHowell, ParallelSquaresGiveTheCentroidFactorExactly) {
  // From the centroid the opposite square's edges project to x, y = ±0.5/gap: ±1, ±0.5, ±0.25 for
  // gaps 0.5, 1, 2, all on pixel boundaries at resolutions divisible by 8, so no pixel is cut and
  // the only error left is rounding (the delta factors are each pixel's exact factor).
  struct Case {
    double gap, howell, centroid;
  };
  // Centroid values: 4 × element_to_parallel_rectangle_corner(0.5, 0.5, gap).
  for (const Case c :
       {Case{0.5, 0.415253284, 0.554126424}, Case{1.0, 0.199824896, 0.239456470}, Case{2.0, 0.068589589, 0.073477635}}) {
    const FormFactorScene s = testing::parallel_squares(c.gap);
    EXPECT_NEAR(howell::parallel_opposed_rectangles(1, 1, c.gap), c.howell, 1e-9);
    EXPECT_NEAR(centroid_factor(s, 0, 1), c.centroid, 1e-9);
    for (int res : {32, 128}) {
      HemicubeStats stats;
      const FormFactorMatrix f = hemicube_form_factors(s, at(res), &stats);
      EXPECT_NEAR(f(0, 1), centroid_factor(s, 0, 1), 1e-13) << c.gap << " at " << res;
      EXPECT_EQ(f(0, 1), f(1, 0));  // mirror images: the same pixels
      EXPECT_EQ(stats.max_reciprocity_error, 0.0);
      // The centroid sees the opposite square at its most head-on: it overestimates, by 33 % at
      // gap 0.5, 20 % at 1 and 7 % at 2.
      EXPECT_GT(f(0, 1), c.howell);
    }
  }
}

TEST(HemicubeHowell, PerpendicularSquaresWithinTheirDiagonalPixels) {
  // Seen from either centroid the other square fills one side face and a trapezoid of the top face
  // bounded by the diagonals |x| = |y|, which run through pixel centres. The error is at most the
  // delta-factor mass of the pixels on those diagonals: res/4 pixels on each, each at most
  // h²/(π(1 + x² + y²)²) ≤ h²/(π·1.5²) there (|x| = |y| ≥ ½), h = 2/res.
  const FormFactorScene s = testing::perpendicular_squares();
  const double exact_point = centroid_factor(s, 0, 1);
  EXPECT_NEAR(exact_point, centroid_factor(s, 1, 0), 1e-15);
  double previous = 1.0;
  for (int res : {32, 128, 512}) {
    const double h = 2.0 / res;
    const double bound = 2.0 * (res / 4) * h * h / (std::numbers::pi * 2.25);
    const FormFactorMatrix f = hemicube_form_factors(s, at(res));
    EXPECT_NEAR(f(0, 1), exact_point, bound) << res;
    EXPECT_NEAR(f(1, 0), exact_point, bound) << res;
    const double error = std::max(std::fabs(f(0, 1) - exact_point), std::fabs(f(1, 0) - exact_point));
    EXPECT_LT(error, previous) << res;
    previous = error;
  }
  // Howell 0.200043776; the centroid sees 0.190135882 (5 % low: the centroid is farther from the
  // shared edge than the average point, where the factor is largest).
  EXPECT_NEAR(howell::perpendicular_rectangles_shared_edge(1, 1, 1), 0.200043776, 1e-9);
  EXPECT_NEAR(exact_point, 0.190135882, 1e-9);
}

TEST(HemicubeHowell, CubeFacesFromTheirCentroids) {
  // The closed cube, one patch a face: every pixel of every hemicube sees a face, so each row sums
  // to 1 up to rounding (the delta factors sum to 1 and the half-open coverage leaves no gaps).
  // Opposite faces get the centroid factor exactly (edges on pixel boundaries, as above); the four
  // adjacent faces share the rest, equally up to the diagonal pixels.
  const FormFactorScene s = testing::closed_cube(1);
  const double opposite = centroid_factor(s, 0, 1);
  const double adjacent = (1.0 - opposite) / 4.0;
  EXPECT_NEAR(adjacent, centroid_factor(s, 0, 2), 1e-12);
  const int res = 128;
  const double h = 2.0 / res, diagonal_mass = 2.0 * (res / 4) * h * h / (std::numbers::pi * 2.25);
  HemicubeStats stats;
  const FormFactorMatrix f = hemicube_form_factors(s, at(res), &stats);
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(stats.row_sums[static_cast<std::size_t>(i)], 1.0, 1e-13) << i;
    EXPECT_EQ(f(i, i), 0.0);
    const int opposite_face = i ^ 1;  // faces come in opposite pairs: (0,1), (2,3), (4,5)
    for (int j = 0; j < 6; ++j) {
      if (j == i) continue;
      if (j == opposite_face) EXPECT_NEAR(f(i, j), opposite, 1e-13) << i << "→" << j;
      else EXPECT_NEAR(f(i, j), adjacent, diagonal_mass) << i << "→" << j;
    }
  }
  // Against Howell (opposite 0.199824896, adjacent 0.200043776) the centroid bias: +20 % and −5 %.
  EXPECT_NEAR(opposite, 0.239456470, 1e-9);
}

TEST(HemicubeHowell, SubdividingTheCubeFacesRemovesTheCentroidBias) {
  // Each face cut into k × k patches; the factor between whole faces is the area-weighted sum over
  // their patches. The centroid bias falls like 1/k² (the point factor's variation over a patch is
  // second order about its centroid); at k = 8 it is below 0.3 % for opposite faces and 0.2 % for
  // adjacent ones (measured at resolution 128: opposite +0.96 % at k = 4, +0.24 % at k = 8;
  // adjacent −0.06 % and −0.15 % at k = 8 for the two walls, the second with more aliasing as its
  // edges cross the pixel grid's diagonals).
  const double opposite = howell::parallel_opposed_rectangles(1, 1, 1);
  const double adjacent = howell::perpendicular_rectangles_shared_edge(1, 1, 1);
  double previous_opposite = 1.0, previous_adjacent = 1.0, other_adjacent = 1.0;
  for (int k : {1, 2, 4, 8}) {
    const FormFactorScene s = testing::closed_cube(k);
    const int kk = k * k;
    const FormFactorMatrix f = hemicube_form_factors(s, at(128));
    const double e_opposite = std::fabs(testing::group_factor(s, f, 0, kk, kk, 2 * kk) - opposite) / opposite;
    const double e_adjacent = std::fabs(testing::group_factor(s, f, 0, kk, 2 * kk, 3 * kk) - adjacent) / adjacent;
    other_adjacent = std::fabs(testing::group_factor(s, f, 0, kk, 4 * kk, 5 * kk) - adjacent) / adjacent;
    EXPECT_LT(e_opposite, previous_opposite) << k;
    EXPECT_LT(e_adjacent, previous_adjacent) << k;
    previous_opposite = e_opposite;
    previous_adjacent = e_adjacent;
  }
  EXPECT_LT(previous_opposite, 3e-3);
  EXPECT_LT(previous_adjacent, 2e-3);
  EXPECT_LT(other_adjacent, 2e-3);
}

}  // namespace
}  // namespace radbake::formfactor
