#include <stdexcept>

#include <gtest/gtest.h>

#include "lightmap/shelf_packer.h"

namespace radbake::lightmap {
namespace {

TEST(ShelfPacker, PlacesEveryRectangleInsideTheStripWithoutOverlap) {
  std::vector<RectSize> rects;
  for (int i = 0; i < 40; ++i) rects.push_back({1 + (i * 7) % 13, 1 + (i * 5) % 11});
  const int width = 30;
  const Packing packing = pack_shelves(rects, width);
  ASSERT_EQ(packing.placements.size(), rects.size());
  for (std::size_t a = 0; a < rects.size(); ++a) {
    const Placement pa = packing.placements[a];
    EXPECT_GE(pa.x, 0);
    EXPECT_GE(pa.y, 0);
    EXPECT_LE(pa.x + rects[a].width, width);
    EXPECT_LE(pa.y + rects[a].height, packing.height);
    for (std::size_t b = a + 1; b < rects.size(); ++b) {
      const Placement pb = packing.placements[b];
      const bool apart = pa.x + rects[a].width <= pb.x || pb.x + rects[b].width <= pa.x || pa.y + rects[a].height <= pb.y ||
                         pb.y + rects[b].height <= pa.y;
      EXPECT_TRUE(apart) << "rectangles " << a << " and " << b << " overlap";
    }
  }
}

TEST(ShelfPacker, FillsAShelfBeforeOpeningTheNext) {
  // Four 5 × 4 in a strip of 10: two shelves of two, 8 rows.
  const Packing packing = pack_shelves({{5, 4}, {5, 4}, {5, 4}, {5, 4}}, 10);
  EXPECT_EQ(packing.height, 8);
  EXPECT_EQ(packing.placements[0].x, 0);
  EXPECT_EQ(packing.placements[1].x, 5);
  EXPECT_EQ(packing.placements[2].y, 4);
}

TEST(ShelfPacker, RefusesARectangleWiderThanTheStrip) {
  EXPECT_THROW(pack_shelves({{11, 1}}, 10), std::invalid_argument);
  EXPECT_THROW(pack_shelves({{0, 1}}, 10), std::invalid_argument);
}

}  // namespace
}  // namespace radbake::lightmap
