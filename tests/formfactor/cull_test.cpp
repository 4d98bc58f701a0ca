// Culling: a box on a floor hides the floor patches entirely under it from every method that sees
// occlusion, and those patches (only those: not the one it partly covers) leave the solve; an
// empty room culls nothing; the reduced matrix is F restricted to the kept patches.
#include "formfactor/cull.h"

#include <gtest/gtest.h>

#include <vector>

#include "ff_test_scenes.h"
#include "formfactor/method.h"

namespace radbake {
namespace {

using formfactor::testing::add_box_on_floor;

// A floor of 8 × 8 patches (cells of 1/8) under a one-patch ceiling at z = 1, and a box standing on
// it over x 0.25 … 0.53125, y 0.25 … 0.5: it covers cells (2, 2), (3, 2), (2, 3), (3, 3) wholly and
// a quarter of cells (4, 2) and (4, 3), whose centres stay outside it.
FormFactorScene box_on_floor() {
  FormFactorScene s;
  for (PatchPolygon& p : formfactor::testing::grid({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 8)) s.patches.push_back(std::move(p));
  s.patches.push_back(formfactor::testing::make_patch(formfactor::testing::parallelogram({0, 0, 1}, {0, 1, 0}, {1, 0, 0})));
  add_box_on_floor(s, 0.25, 0.53125, 0.25, 0.5, 0.25, 1);
  return s;
}

const std::vector<int> kCovered{2 * 8 + 2, 2 * 8 + 3, 3 * 8 + 2, 3 * 8 + 3};

FormFactorMethod method(const std::string& name) {
  FormFactorMethod m;
  m.name = name;
  m.samples = 4;
  m.resolution = 64;
  return m;
}

class CullWithOcclusion : public ::testing::TestWithParam<std::string> {};

TEST_P(CullWithOcclusion, FloorPatchesWhollyUnderTheBoxAndOnlyThoseAreCulled) {
  const FormFactorScene s = box_on_floor();
  const FormFactorMatrix f = compute_form_factors(s, method(GetParam()));
  // Surfaces: 0 the floor, 1 the ceiling, 2 the box.
  std::vector<int> surface(s.patches.size(), 2);
  for (int i = 0; i < 64; ++i) surface[static_cast<std::size_t>(i)] = 0;
  surface[64] = 1;
  const CullResult c = cull_unseen_patches(s, f, surface);
  EXPECT_EQ(c.culled, kCovered);
  EXPECT_NEAR(c.culled_area, 4.0 / 64.0, 1e-15);
  ASSERT_EQ(c.culled_by_surface.size(), 1u);
  EXPECT_EQ(c.culled_by_surface[0].surface, 0);
  EXPECT_EQ(c.culled_by_surface[0].patches, 4);
  ASSERT_EQ(c.kept.size(), s.patches.size() - 4);
  EXPECT_EQ(c.reduced.patch_count, static_cast<int>(c.kept.size()));
  for (std::size_t a = 0; a < c.kept.size(); ++a) {
    EXPECT_EQ(c.reduced_index[static_cast<std::size_t>(c.kept[a])], static_cast<int>(a));
    for (std::size_t b = 0; b < c.kept.size(); ++b)
      ASSERT_EQ(c.reduced(static_cast<int>(a), static_cast<int>(b)), f(c.kept[a], c.kept[b]));
  }
  for (int i : kCovered) EXPECT_EQ(c.reduced_index[static_cast<std::size_t>(i)], -1);
  if (GetParam() != "hemicube") {
    EXPECT_EQ(c.culled_column_flux, 0.0);  // reciprocal
  }
}

INSTANTIATE_TEST_SUITE_P(Methods, CullWithOcclusion, ::testing::Values("raycast", "hemicube", "high"));

TEST(Cull, AnEmptyRoomCullsNothing) {
  FormFactorScene s = formfactor::testing::closed_cube(4);
  s.patches.erase(s.patches.begin() + 16, s.patches.begin() + 32);  // the open Cornell shell
  for (const std::string name : {"exact-unoccluded", "high"}) {
    const CullResult c = cull_unseen_patches(s, compute_form_factors(s, method(name)));
    EXPECT_TRUE(c.culled.empty()) << name;
    EXPECT_EQ(c.culled_area, 0.0);
    EXPECT_EQ(c.kept.size(), s.patches.size());
    EXPECT_TRUE(c.culled_by_surface.empty());
  }
}

TEST(Cull, AZeroRowCullsAndTheColumnItLosesIsReported) {
  // Not reciprocal, as a hemicube may be: patch 0 gathers nothing but patch 1 sends it 0.25 (a leak
  // into a patch that sees nothing), patch 2 exchanges nothing at all.
  FormFactorScene s;
  for (int k = 0; k < 3; ++k)
    s.patches.push_back(
        formfactor::testing::make_patch(formfactor::testing::parallelogram({2.0 * k, 0, 0}, {1, 0, 0}, {0, 1, 0})));
  s.patches[1].area = 2.0;  // only the flux reads it
  FormFactorMatrix f{3, std::vector<double>(9, 0.0)};
  f(1, 0) = 0.25;
  const CullResult c = cull_unseen_patches(s, f);
  EXPECT_EQ(c.kept, (std::vector<int>{1}));
  EXPECT_EQ(c.culled, (std::vector<int>{0, 2}));
  EXPECT_EQ(c.reduced.patch_count, 1);
  EXPECT_EQ(c.reduced(0, 0), 0.0);
  EXPECT_EQ(c.culled_column_flux, 0.5);
}

TEST(Cull, MismatchedSizesAreRefused) {
  const FormFactorScene s = formfactor::testing::parallel_squares(1.0);
  EXPECT_THROW(cull_unseen_patches(s, FormFactorMatrix{3, std::vector<double>(9, 0.0)}), std::invalid_argument);
  const std::vector<int> one_surface{0};
  EXPECT_THROW(cull_unseen_patches(s, FormFactorMatrix{2, std::vector<double>(4, 0.0)}, one_surface), std::invalid_argument);
}

}  // namespace
}  // namespace radbake
