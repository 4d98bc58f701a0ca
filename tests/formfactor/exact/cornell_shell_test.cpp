// The kernel on the configuration the issue measures against: the open Cornell shell (five walls of
// the unit cube, each cut into a grid), every pair against the exact offset-rectangle formulas; and
// the closed cube cut the same way, whose rows must sum to 1.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "formfactor/exact/axis_rectangles.h"
#include "formfactor/exact/polygon_to_polygon.h"

namespace radbake::formfactor::exact {
namespace {

// The walls of the unit cube facing inward, each cut into cells × cells patches; the front wall
// (z = 1) only when closed.
std::vector<AxisRectangle> cube_patches(int cells, bool closed) {
  std::vector<AxisRectangle> patches;
  const double step = 1.0 / cells;
  for (int axis = 0; axis < 3; ++axis)
    for (bool high : {false, true}) {
      if (axis == 2 && high && !closed) continue;
      for (int a = 0; a < cells; ++a)
        for (int b = 0; b < cells; ++b)
          patches.push_back({axis, high ? 1.0 : 0.0, high ? -1 : 1, {a * step, (a + 1) * step}, {b * step, (b + 1) * step}});
    }
  return patches;
}

TEST(CornellShell, EveryPairMatchesTheOffsetRectangleFormulas) {
  const std::vector<AxisRectangle> patches = cube_patches(4, false);
  ASSERT_EQ(patches.size(), 80u);
  std::vector<double> relative_errors;
  for (std::size_t i = 0; i < patches.size(); ++i)
    for (std::size_t j = i + 1; j < patches.size(); ++j) {
      const double exact = axis_rectangles_area_form_factor(patches[i], patches[j]);
      const double kernel = area_form_factor(patches[i].corners(), patches[j].corners());
      if (exact == 0.0) {
        EXPECT_EQ(kernel, 0.0) << i << " " << j;  // coplanar
        continue;
      }
      relative_errors.push_back(std::fabs(kernel - exact) / exact);
    }
  std::sort(relative_errors.begin(), relative_errors.end());
  const double median = relative_errors[relative_errors.size() / 2];
  EXPECT_LT(relative_errors.back(), 1e-10);
  EXPECT_LT(median, 1e-12);
  RecordProperty("median_relative_error", std::to_string(median));
  RecordProperty("worst_relative_error", std::to_string(relative_errors.back()));
}

TEST(CornellShell, ClosedCubeRowsSumToOne) {
  const std::vector<AxisRectangle> patches = cube_patches(4, true);
  for (std::size_t i = 0; i < patches.size(); ++i) {
    double row = 0.0;
    for (std::size_t j = 0; j < patches.size(); ++j) row += form_factor(patches[i].corners(), patches[j].corners());
    EXPECT_NEAR(row, 1.0, 1e-9) << i;
  }
}

}  // namespace
}  // namespace radbake::formfactor::exact
