#include <stdexcept>

#include <gtest/gtest.h>

#include "image/image.h"

namespace radbake::image {
namespace {

// Grey pixels of luminance 0.01, 0.02, …, 1.00 (shuffled by a stride), plus background.
LinearImage hundred_levels_and_background(int background) {
  LinearImage image(100 + background, 1);
  for (int i = 0; i < 100; ++i) {
    const float level = static_cast<float>((i * 37) % 100 + 1) / 100.0f;
    image.set(i, 0, {level, level, level});
  }
  return image;
}

TEST(AutoExposure, MapsTheNearestRankPercentileToWhite) {
  const LinearImage image = hundred_levels_and_background(0);
  // 99th percentile of 100 values: the 99th smallest, 0.99 (grey: luminance = the value, since
  // the Rec. 709 weights sum to 1).
  EXPECT_NEAR(auto_exposure(image, 0.99, 0.9), 0.9 / 0.99, 1e-6);
  EXPECT_NEAR(auto_exposure(image, 0.5, 0.5), 0.5 / 0.50, 1e-6);
  EXPECT_NEAR(auto_exposure(image, 1.0, 1.0), 1.0, 1e-6);
  EXPECT_NEAR(auto_exposure(image, 0.001, 1.0), 100.0, 1e-4);  // rank 1: the darkest, 0.01
}

TEST(AutoExposure, IgnoresEmptyPixels) {
  // 900 black background pixels would put the 99th percentile at 0.90 if counted
  // (rank 990 of 1000 → the 90th level); they are not.
  EXPECT_NEAR(auto_exposure(hundred_levels_and_background(900), 0.99, 0.9), 0.9 / 0.99, 1e-6);
}

TEST(AutoExposure, WeighsChannelsByRec709Luminance) {
  LinearImage image(1, 1);
  image.set(0, 0, {0.0f, 1.0f, 0.0f});  // luminance 0.7152
  EXPECT_NEAR(auto_exposure(image, 1.0, 0.9), 0.9 / 0.7152, 1e-6);
  image.set(0, 0, {1.0f, 0.0f, 1.0f});  // 0.2126 + 0.0722
  EXPECT_NEAR(auto_exposure(image, 1.0, 0.9), 0.9 / 0.2848, 1e-6);
}

TEST(AutoExposure, AnEmptyImageKeepsUnitExposure) {
  EXPECT_EQ(auto_exposure(LinearImage(4, 4)), 1.0);
  EXPECT_EQ(auto_exposure(LinearImage()), 1.0);
}

TEST(AutoExposure, RefusesBadParameters) {
  const LinearImage image = hundred_levels_and_background(0);
  EXPECT_THROW(auto_exposure(image, 0.0, 0.9), std::invalid_argument);
  EXPECT_THROW(auto_exposure(image, 1.5, 0.9), std::invalid_argument);
  EXPECT_THROW(auto_exposure(image, 0.9, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace radbake::image
