// The axis-aligned oracle: orientation of the corners, the cube's factors, and clipping of the part
// of one wall that reaches behind another.
#include "formfactor/exact/axis_rectangles.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "formfactor/exact/howell.h"
#include "formfactor/exact/polygon_plane.h"

namespace radbake::formfactor::exact {
namespace {

TEST(AxisRectangles, CornersRunCounterClockwiseSeenFromTheFacingSide) {
  for (int axis = 0; axis < 3; ++axis)
    for (int facing : {-1, 1}) {
      const AxisRectangle r{axis, 0.5, facing, {0, 2}, {1, 4}};
      const std::array<glm::dvec3, 4> c = r.corners();
      glm::dvec3 expected(0.0);
      expected[axis] = facing * 2.0 * r.area();
      const glm::dvec3 n = newell_normal(c);
      EXPECT_NEAR(glm::length(n - expected), 0.0, 1e-14) << axis << " " << facing;
      for (const glm::dvec3& x : c) EXPECT_EQ(x[axis], 0.5);
    }
}

// The inside of the unit cube: face k faces inward.
AxisRectangle cube_face(int axis, bool high) { return {axis, high ? 1.0 : 0.0, high ? -1 : 1, {0, 1}, {0, 1}}; }

TEST(AxisRectangles, CubeFacesSeeOppositeAndAdjacentFacesAsHowellSays) {
  EXPECT_NEAR(axis_rectangles_area_form_factor(cube_face(2, false), cube_face(2, true)), 0.199824896, 1e-9);
  EXPECT_NEAR(axis_rectangles_area_form_factor(cube_face(2, false), cube_face(0, false)), 0.200043776, 1e-9);
  EXPECT_NEAR(axis_rectangles_area_form_factor(cube_face(1, true), cube_face(0, true)), 0.200043776, 1e-9);
  EXPECT_EQ(axis_rectangles_area_form_factor(cube_face(2, false), cube_face(2, false)), 0.0);
  double row = 0.0;
  for (int axis = 0; axis < 3; ++axis)
    for (bool high : {false, true}) row += axis_rectangles_area_form_factor(cube_face(1, false), cube_face(axis, high));
  EXPECT_NEAR(row, 1.0, 1e-12);
}

TEST(AxisRectangles, BacksAndTheFarSideOfAPlaneExchangeNothing) {
  // Parallel planes facing the same way, and facing each other the wrong way round.
  EXPECT_EQ(axis_rectangles_area_form_factor({2, 0, 1, {0, 1}, {0, 1}}, {2, 1, 1, {0, 1}, {0, 1}}), 0.0);
  EXPECT_EQ(axis_rectangles_area_form_factor({2, 1, 1, {0, 1}, {0, 1}}, {2, 0, -1, {0, 1}, {0, 1}}), 0.0);
  // A wall wholly behind the floor's plane.
  EXPECT_EQ(axis_rectangles_area_form_factor({1, 0, 1, {0, 1}, {0, 1}}, {0, 0, 1, {-1, 0}, {0, 1}}), 0.0);
}

TEST(AxisRectangles, AWallThroughTheFloorCountsOnlyWhatIsInFrontOfEach) {
  // Floor y = 0 facing +y, x ∈ [−1, 1], z ∈ [0, 1] (u is z, v is x for normal axis y).
  const AxisRectangle floor{1, 0.0, 1, {0, 1}, {-1, 1}};
  // Wall x = 0 facing +x, y ∈ [−1, 1], z ∈ [0, 1]: half above the floor, half below.
  const AxisRectangle wall{0, 0.0, 1, {-1, 1}, {0, 1}};
  // Only the floor's x > 0 half sees the wall's y > 0 half, which share an edge.
  EXPECT_NEAR(axis_rectangles_area_form_factor(floor, wall), howell::perpendicular_rectangles_shared_edge(1, 1, 1), 1e-15);
  EXPECT_NEAR(axis_rectangles_area_form_factor(wall, floor), howell::perpendicular_rectangles_shared_edge(1, 1, 1), 1e-15);
}

}  // namespace
}  // namespace radbake::formfactor::exact
