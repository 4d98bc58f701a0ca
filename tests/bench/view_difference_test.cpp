#include "bench/view_difference.h"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "bench/field_error.h"

namespace radbake::bench {
namespace {

image::LinearImage uniform(int w, int h, glm::vec3 c) {
  image::LinearImage i(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) i.set(x, y, c);
  return i;
}

PixelMask all(int w, int h) { return PixelMask(static_cast<std::size_t>(w * h), 1); }

TEST(ViewDifference, IdenticalViewsDifferByNothing) {
  const image::LinearImage ref = uniform(8, 4, {0.2f, 0.5f, 0.1f});
  const ViewDifference d = view_difference(ref, ref, all(8, 4));
  EXPECT_EQ(d.rms, 0);
  EXPECT_EQ(d.p99, 0);
  EXPECT_EQ(d.pixels, 32u);
}

TEST(ViewDifference, AUniformImageScaledBy1_1DiffersBy0_1) {
  const image::LinearImage ref = uniform(10, 10, {0.4f, 0.4f, 0.4f});
  const image::LinearImage view = uniform(10, 10, {0.44f, 0.44f, 0.44f});
  const ViewDifference d = view_difference(view, ref, all(10, 10));
  EXPECT_NEAR(d.rms, 0.1, 1e-6);  // float pixels: 0.44f / 0.4f is 1.1 to about 1e-7
  EXPECT_NEAR(d.p99, 0.1, 1e-6);
}

TEST(ViewDifference, RmsIsRelativeToTheMeanAndP99ToEachPixel) {
  // 100 pixels of grey luminance 1, 10 of them brighter by 0.5 in the view: RMS = sqrt(10·0.25/100)
  // over a mean of 1; the 99th-percentile pixel (the 99th smallest) is one of the ten, at 0.5.
  image::LinearImage ref = uniform(10, 10, {1, 1, 1});
  image::LinearImage view = ref;
  for (int x = 0; x < 10; ++x) view.set(x, 0, {1.5f, 1.5f, 1.5f});
  const ViewDifference d = view_difference(view, ref, all(10, 10));
  EXPECT_NEAR(d.rms, std::sqrt(10 * 0.25 / 100), 1e-6);
  EXPECT_NEAR(d.p99, 0.5, 1e-6);
}

TEST(ViewDifference, OnlyMaskedPixelsCountAndShadowsAreJudgedAgainstATenthOfTheMean) {
  // Reference: 50 lit pixels at 1 and 50 in shadow at 0.001, which the view doubles; one more pixel,
  // outside the mask (background), that the view gets wildly wrong.
  image::LinearImage ref = uniform(101, 1, {1, 1, 1});
  for (int x = 50; x < 100; ++x) ref.set(x, 0, {0.001f, 0.001f, 0.001f});
  image::LinearImage view = ref;
  for (int x = 50; x < 100; ++x) view.set(x, 0, {0.002f, 0.002f, 0.002f});
  view.set(100, 0, {50, 50, 50});
  PixelMask mask = all(101, 1);
  mask[100] = 0;
  const ViewDifference d = view_difference(view, ref, mask);
  EXPECT_EQ(d.pixels, 100u);
  const double mean = (50 + 50 * 0.001) / 100;
  EXPECT_NEAR(d.rms, std::sqrt(50 * 0.001 * 0.001 / 100) / mean, 1e-6);
  // Each shadow pixel is off by 0.001 against a floor of 0.1·mean, not by 100 % of its own level.
  EXPECT_NEAR(d.p99, 0.001 / (kDarkFraction * mean), 1e-5);
}

TEST(ViewDifference, LuminanceIsRec709) {
  EXPECT_NEAR(luminance({1, 0, 0}), 0.2126, 1e-7);
  EXPECT_NEAR(luminance({0, 1, 0}), 0.7152, 1e-7);
  EXPECT_NEAR(luminance({0, 0, 1}), 0.0722, 1e-7);
}

TEST(ViewDifference, RefusesMismatchedSizesAndABlackReference) {
  const image::LinearImage a = uniform(4, 4, {1, 1, 1});
  EXPECT_THROW(view_difference(uniform(4, 5, {1, 1, 1}), a, all(4, 4)), std::invalid_argument);
  EXPECT_THROW(view_difference(a, a, all(4, 5)), std::invalid_argument);
  EXPECT_THROW(view_difference(a, uniform(4, 4, {0, 0, 0}), all(4, 4)), std::invalid_argument);
  EXPECT_THROW(view_difference(a, a, PixelMask(16, 0)), std::invalid_argument);
}

TEST(DifferencePicture, IsWhereEqualRedWhereBrighterBlueWhereDarkerBlackOutsideTheMask) {
  image::LinearImage ref = uniform(4, 1, {1, 1, 1});
  image::LinearImage view = ref;
  view.set(1, 0, {1.25f, 1.25f, 1.25f});     // +25 % of the mean: full red
  view.set(2, 0, {0.875f, 0.875f, 0.875f});  // −12.5 %: half-way to blue
  PixelMask mask = all(4, 1);
  mask[3] = 0;
  const image::LinearImage p = difference_picture(view, ref, mask);
  // Luminance weights sum to 1 only to double rounding: colours within 1e-6.
  const auto expect_colour = [&](int x, glm::vec3 want) {
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(p.at(x, 0)[c], want[c], 1e-6) << "pixel " << x << " channel " << c;
  };
  expect_colour(0, {1, 1, 1});
  expect_colour(1, {1, 0, 0});
  expect_colour(2, {0.5f, 0.5f, 1});
  expect_colour(3, {0, 0, 0});
}

}  // namespace
}  // namespace radbake::bench
