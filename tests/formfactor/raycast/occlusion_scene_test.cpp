// The Embree scene's segment queries: blocked by others, never by the pair's own patches, robust
// through the diagonal of a split quad, and the same answer from every packet width.
#include "formfactor/raycast/occlusion_scene.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "ff_test_scenes.h"

namespace radbake::formfactor::raycast {
namespace {

// Unit squares at z = 0 (patch 0) and z = 1 (patch 1), an occluder [0.25, 0.75]² at z = 0.5, and
// a patch 2 standing beside them in the plane z = 0 (coplanar with patch 0, sharing its edge x = 1).
FormFactorScene scene() {
  FormFactorScene s = testing::parallel_squares(1.0);
  s.patches.push_back(testing::make_patch(testing::parallelogram({1, 0, 0}, {1, 0, 0}, {0, 1, 0})));
  s.occluders.push_back(testing::square_occluder(0.25, 0.25, 0.5, 0.5));
  return s;
}

std::vector<std::uint8_t> query(const OcclusionScene& o, const std::vector<glm::dvec3>& from, const std::vector<glm::dvec3>& to,
                                int a, int b) {
  std::vector<std::uint8_t> out(from.size(), 9);
  o.blocked(from, to, a, b, out);
  return out;
}

TEST(OcclusionScene, OccluderBlocksAndOpenSpaceDoesNot) {
  const OcclusionScene o(scene(), 2.0, 0);
  EXPECT_EQ(o.triangle_count(), 8u);  // four quads, two triangles each
  // Straight up through the occluder's centre, and through its split diagonal (x = y): blocked.
  // Straight up at x = 0.1, beside it: clear.
  const auto out = query(o, {{0.5, 0.5, 0}, {0.4, 0.4, 0}, {0.1, 0.5, 0}}, {{0.5, 0.5, 1}, {0.4, 0.4, 1}, {0.1, 0.5, 1}}, 0, 1);
  EXPECT_EQ(out, (std::vector<std::uint8_t>{1, 1, 0}));
}

TEST(OcclusionScene, ThePairsOwnPatchesNeverBlock) {
  const OcclusionScene o(scene(), 2.0, 0);
  // From patch 0 to patch 1 beside the occluder: the segment's ends lie on the two patches.
  EXPECT_EQ(query(o, {{0.1, 0.1, 0}}, {{0.9, 0.1, 1}}, 0, 1), (std::vector<std::uint8_t>{0}));
  // A segment crossing patch 1 (from below it to above it) is blocked by it, unless patch 1 is one
  // of the pair.
  EXPECT_EQ(query(o, {{0.1, 0.1, 0.9}}, {{0.1, 0.1, 1.1}}, 0, 2), (std::vector<std::uint8_t>{1}));
  EXPECT_EQ(query(o, {{0.1, 0.1, 0.9}}, {{0.1, 0.1, 1.1}}, 0, 1), (std::vector<std::uint8_t>{0}));
}

TEST(OcclusionScene, GrazingStartOverACoplanarNeighbourIsNotAHit) {
  const OcclusionScene o(scene(), 2.0, 0);
  // From patch 0 just inside its edge x = 1 to a point far along, low over patch 2 (coplanar with
  // patch 0): the segment leaves the plane at once; the lift keeps rounding from hitting patch 2.
  EXPECT_EQ(query(o, {{0.999, 0.5, 0}}, {{1.9, 0.5, 0.05}}, 0, 1), (std::vector<std::uint8_t>{0}));
}

TEST(OcclusionScene, APointUnderABlockNextToItsEdgeIsHidden) {
  // A floor (patch 0), a wall at x = −1 facing it (patch 1), and a block standing on the floor over
  // x 0.25 … 0.75. From a floor point 1e-7 inside the block's edge, low towards the wall: the lifted
  // start is still inside the block, so its face x = 0.25 hides the wall. (A segment trimmed at its
  // ends, as before, started outside the block and got through.)
  FormFactorScene s;
  s.patches.push_back(testing::make_patch(testing::parallelogram({-1, 0, 0}, {2, 0, 0}, {0, 1, 0})));
  s.patches.push_back(testing::make_patch(testing::parallelogram({-1, 0, 0}, {0, 1, 0}, {0, 0, 1})));
  testing::add_box_on_floor(s, 0.25, 0.75, 0.25, 0.75, 0.5, 1);
  const OcclusionScene o(s, 3.0, 0);
  EXPECT_EQ(query(o, {{0.25 + 1e-7, 0.5, 0}}, {{-1, 0.5, 0.05}}, 0, 1), (std::vector<std::uint8_t>{1}));
  EXPECT_EQ(query(o, {{0.25 - 1e-7, 0.5, 0}}, {{-1, 0.5, 0.05}}, 0, 1), (std::vector<std::uint8_t>{0}));
}

TEST(OcclusionScene, EveryPacketWidthGivesTheSameAnswers) {
  const OcclusionScene o(scene(), 2.0, 0);
  std::vector<glm::dvec3> from, to;
  for (int k = 0; k < 16; ++k) {
    const double x = (k + 0.5) / 16;
    from.push_back({x, 0.5, 0});
    to.push_back({1 - x, 0.5, 1});
  }
  const auto all = query(o, from, to, 0, 1);
  // The segment from (x, ½, 0) to (1 − x, ½, 1) crosses z = ½ at x = ½: always the occluder.
  for (std::uint8_t b : all) EXPECT_EQ(b, 1);
  for (std::size_t width = 1; width <= 16; ++width) {
    const std::vector<glm::dvec3> f(from.begin(), from.begin() + static_cast<long>(width));
    const std::vector<glm::dvec3> t(to.begin(), to.begin() + static_cast<long>(width));
    EXPECT_EQ(query(o, f, t, 0, 1), std::vector<std::uint8_t>(all.begin(), all.begin() + static_cast<long>(width))) << width;
  }
}

TEST(OcclusionScene, EmptySceneBlocksNothing) {
  const OcclusionScene o(FormFactorScene{}, 1.0, 1);
  EXPECT_EQ(o.triangle_count(), 0u);
  EXPECT_EQ(query(o, {{0, 0, 0}}, {{0, 0, 1}}, 0, 1), (std::vector<std::uint8_t>{0}));
}

}  // namespace
}  // namespace radbake::formfactor::raycast
