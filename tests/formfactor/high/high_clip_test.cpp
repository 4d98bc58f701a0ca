// The high method's exact shadow-clipping visibility (clipped_visibility.h): against the analytic
// shadowed-squares oracle, on the open Cornell shell with its blocks (rows never above 1, unoccluded
// pairs bit for bit the exact factor, covered patches exactly 0), and against an independent
// 32 × 32-point ray estimate on the partly occluded pairs of that shell.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "ff_test_scenes.h"
#include "formfactor/exact/prepared_polygon.h"
#include "formfactor/exact_matrix.h"
#include "formfactor/high/blocker_index.h"
#include "formfactor/high/high.h"
#include "formfactor/raycast/occlusion_scene.h"
#include "formfactor/raycast/pair_estimator.h"
#include "occluded_squares_reference.h"
#include "open_cornell_blocks.h"

namespace radbake::formfactor {
namespace {

HighOptions clip(int points) {
  HighOptions o;
  o.visibility = HighVisibility::clip;
  o.samples_per_pair = points;
  return o;
}

FormFactorScene squares_with(const testing::SquareOccluder& o) {
  FormFactorScene s = testing::parallel_squares(1.0);
  s.occluders.push_back(testing::square_occluder(o.x, o.y, o.side, o.height));
  return s;
}

TEST(HighClip, CompleteBlockingGivesExactlyZeroWithoutRays) {
  const FormFactorScene s = squares_with({0.0, 0.0, 1.0, 0.5});
  for (int n : {1, 4, 16}) {
    HighStats stats;
    const FormFactorMatrix f = high_form_factors(s, clip(n), &stats);
    EXPECT_EQ(f(0, 1), 0.0) << n;
    EXPECT_EQ(f(1, 0), 0.0) << n;
    EXPECT_EQ(stats.pairs_traced, 1u);
    EXPECT_EQ(stats.rays, 0u);
    EXPECT_GE(stats.clip_points, static_cast<std::uint64_t>(n));
  }
}

TEST(HighClip, ShadowedSquaresMatchTheAnalyticOracle) {
  // Off-centre blockers, so that no symmetry makes a rule exact by luck; far and near the source.
  // Measured: 3.0e-3 at 1 point a cell, at most 1.2e-3 at 4 and 16 (the adaptive rule refines the
  // penumbrae until its cells agree to 1e-3 of the pair's factor).
  for (const testing::SquareOccluder o :
       {testing::SquareOccluder{0.35, 0.2, 0.5, 0.5}, testing::SquareOccluder{0.1, 0.3, 0.3, 0.25}}) {
    const double exact = testing::occluded_squares_factor(1.0, o);
    const FormFactorScene s = squares_with(o);
    for (int n : {1, 4, 16}) {
      const FormFactorMatrix f = high_form_factors(s, clip(n));
      const double error = std::fabs(f(0, 1) - exact) / exact;
      RecordProperty("error_" + std::to_string(n) + "_" + std::to_string(o.side), std::to_string(error));
      EXPECT_LT(error, n == 1 ? 5e-3 : 1.5e-3) << n << " " << o.side;
      EXPECT_EQ(f(1, 0), f(0, 1));  // unit areas: one product
    }
  }
}

// Floor cells under a block: b·8 + a, a along z, b along x (open_cornell_blocks.h).
bool under_block(int i) {
  if (i >= 64) return false;
  const int a = i % 8, b = i / 8;
  return (b >= 4 && b <= 5 && a >= 1 && a <= 2) || (b >= 1 && b <= 2 && a >= 4 && a <= 5);
}

// At 2 × 2 points a cell, what the quality presets use.
const FormFactorMatrix& shell_clip() {
  static const FormFactorMatrix f = high_form_factors(testing::open_cornell_with_blocks(), clip(4));
  return f;
}

TEST(HighClip, OpenShellRowsNeverExceedOneAndCoveredPatchesSeeNothing) {
  const FormFactorScene s = testing::open_cornell_with_blocks();
  const FormFactorMatrix& f = shell_clip();
  ASSERT_EQ(f.patch_count, 376);
  double max_row = 0.0;
  for (int i = 0; i < f.patch_count; ++i) {
    double row = 0.0;
    for (int j = 0; j < f.patch_count; ++j) row += f(i, j);
    max_row = std::max(max_row, row);
    if (under_block(i)) {
      EXPECT_EQ(row, 0.0) << i;
      for (int j = 0; j < f.patch_count; ++j) EXPECT_EQ(f(j, i), 0.0) << j << " " << i;
    } else {
      EXPECT_GT(row, 0.1) << i;
    }
  }
  // An open room: no row above 1 but for the rows of block faces that see no opening (exactly 1),
  // where the quadrature error of the pairs' visibility adds up: measured 1 + 1.0e-5 (rays at 16
  // samples: 1 + 4e-4; View3D 1.0028).
  EXPECT_LE(max_row, 1.0 + 2e-5);
  RecordProperty("max_row", std::to_string(max_row));
}

TEST(HighClip, PairsNothingCanBlockAreTheExactFactorToTheLastBit) {
  const FormFactorScene s = testing::open_cornell_with_blocks();
  const FormFactorMatrix exact = exact_unoccluded_form_factors(s);
  const FormFactorMatrix& f = shell_clip();
  const high::BlockerIndex blockers(s, 1e-9 * scene_diagonal(s));
  std::size_t free_pairs = 0, lower = 0;
  for (int i = 0; i < f.patch_count; ++i)
    for (int j = i + 1; j < f.patch_count; ++j) {
      EXPECT_LE(f(i, j), exact(i, j));
      lower += f(i, j) < exact(i, j);
      const exact::PreparedPolygon pi(s.patches[static_cast<std::size_t>(i)].vertices);
      const exact::PreparedPolygon pj(s.patches[static_cast<std::size_t>(j)].vertices);
      if (blockers.may_block(pi.vertices(), pi.plane(), i, pj.vertices(), pj.plane(), j)) continue;
      ++free_pairs;
      ASSERT_EQ(f(i, j), exact(i, j)) << i << " " << j;
      ASSERT_EQ(f(j, i), exact(j, i)) << i << " " << j;
    }
  EXPECT_GT(free_pairs, 30000u);
  EXPECT_GT(lower, 5000u);
}

// The independent estimate: the ray caster's pair estimator at 32 × 32 jittered points on each
// patch (1,024² Embree rays a pair, the exact point-to-polygon kernel at the source points).
TEST(HighClip, PartlyOccludedPairsAgreeWithA32x32RayEstimate) {
  const FormFactorScene s = testing::open_cornell_with_blocks();
  const FormFactorMatrix exact = exact_unoccluded_form_factors(s);
  const FormFactorMatrix& f = shell_clip();
  std::vector<std::pair<int, int>> partly;
  for (int i = 0; i < f.patch_count; ++i)
    for (int j = i + 1; j < f.patch_count; ++j) {
      const double v = f(i, j) / exact(i, j);
      if (exact(i, j) > 0.0 && v > 0.02 && v < 0.98) partly.emplace_back(i, j);
    }
  ASSERT_GT(partly.size(), 2000u);
  const double scale = scene_diagonal(s);
  const raycast::OcclusionScene occlusion(s, scale, 0);
  std::vector<raycast::PreparedPatch> prepared;
  for (const PatchPolygon& p : s.patches) prepared.emplace_back(p);
  raycast::PairEstimator reference(prepared, occlusion, 1024, 7, scale);
  std::vector<double> errors;
  const std::size_t kPairs = 48, stride = partly.size() / kPairs;
  for (std::size_t k = 0; k < kPairs; ++k) {
    const auto [i, j] = partly[k * stride];
    const double ref = reference.estimate(i, j);
    errors.push_back(std::fabs(f(i, j) - ref) / ref);
  }
  std::sort(errors.begin(), errors.end());
  const double median = errors[errors.size() / 2];
  RecordProperty("median", std::to_string(median));
  RecordProperty("worst", std::to_string(errors.back()));
  // View3D's median on these pairs against such an estimate: 1.5e-3 (issue 16). Measured here
  // 1.1e-3 on 200 pairs, the estimate's own noise being about 8e-4 (README "Visibility").
  EXPECT_LT(median, 1.5e-3);
}

}  // namespace
}  // namespace radbake::formfactor
