#include <random>

#include <gtest/gtest.h>

#include "lightmap/nearest_texel.h"

namespace radbake::lightmap {
namespace {

long long squared_distance(int a, int b, int width) {
  const long long dx = a % width - b % width, dy = a / width - b / width;
  return dx * dx + dy * dy;
}

// Against brute force: the seed chosen is a seed, and no seed is nearer.
TEST(NearestSeed, IsTheExactEuclideanNearestOnRandomMasks) {
  std::mt19937 random(5);
  for (int trial = 0; trial < 60; ++trial) {
    const int width = 1 + static_cast<int>(random() % 23), height = 1 + static_cast<int>(random() % 19);
    const double density = trial % 3 == 0 ? 0.02 : 0.2;
    std::vector<bool> seed(static_cast<std::size_t>(width * height));
    std::vector<int> seeds;
    for (int t = 0; t < width * height; ++t)
      if (std::uniform_real_distribution<double>(0, 1)(random) < density)
        seed[static_cast<std::size_t>(t)] = true, seeds.push_back(t);
    const std::vector<int> nearest = nearest_seed(seed, width, height);
    for (int t = 0; t < width * height; ++t) {
      const int n = nearest[static_cast<std::size_t>(t)];
      if (seeds.empty()) {
        EXPECT_EQ(n, -1);
        continue;
      }
      ASSERT_GE(n, 0);
      ASSERT_TRUE(seed[static_cast<std::size_t>(n)]) << "trial " << trial << " texel " << t;
      long long best = -1;
      for (int s : seeds)
        if (best < 0 || squared_distance(t, s, width) < best) best = squared_distance(t, s, width);
      EXPECT_EQ(squared_distance(t, n, width), best) << "trial " << trial << " texel " << t;
    }
  }
}

TEST(NearestSeed, ASeedIsItsOwnNearest) {
  std::vector<bool> seed(12, false);
  seed[5] = true;
  seed[6] = true;
  const std::vector<int> nearest = nearest_seed(seed, 4, 3);
  EXPECT_EQ(nearest[5], 5);
  EXPECT_EQ(nearest[6], 6);
  EXPECT_EQ(nearest[4], 5);   // (0, 1) → (1, 1)
  EXPECT_EQ(nearest[11], 6);  // (3, 2) → (2, 1), √2 away; (1, 1) is √5
}

}  // namespace
}  // namespace radbake::lightmap
