// The display mapping against values computed by hand from IEC 61966-2-1 and the curves' formulas.
#include <cmath>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

#include "image/image.h"

namespace radbake::image {
namespace {

TEST(SrgbEncode, MatchesTheStandardOnBothSegments) {
  EXPECT_EQ(srgb_encode(0.0), 0.0);
  EXPECT_DOUBLE_EQ(srgb_encode(1.0), 1.0);  // 1.055 − 0.055 in binary: within an ulp
  // Linear segment: 12.92 · 0.002 = 0.02584.
  EXPECT_DOUBLE_EQ(srgb_encode(0.002), 0.02584);
  // Power segment: 1.055 · 0.5^(1/2.4) − 0.055 = 0.735356983...
  EXPECT_NEAR(srgb_encode(0.5), 0.7353569830524495, 1e-15);
  // The two segments meet at the threshold (to the standard's 4 digits: 0.040450 vs 0.040448).
  EXPECT_NEAR(srgb_encode(0.0031308), 0.04045, 1e-6);
  EXPECT_NEAR(1.055 * std::pow(0.0031308, 1.0 / 2.4) - 0.055, 0.04045, 1e-5);
}

TEST(DisplayByte, HandComputedBytes) {
  const ToneMap unit{};
  EXPECT_EQ(display_byte(0.0, unit), 0);
  EXPECT_EQ(display_byte(1.0, unit), 255);
  EXPECT_EQ(display_byte(0.5, unit), 188);       // 0.73536 · 255 = 187.52
  EXPECT_EQ(display_byte(0.0031308, unit), 10);  // 0.04045 · 255 = 10.31
  EXPECT_EQ(display_byte(0.18, unit), 118);      // 0.46135 · 255 = 117.64
  EXPECT_EQ(display_byte(-3.0, unit), 0);        // negative light clamps to black
  EXPECT_EQ(display_byte(7.0, unit), 255);       // clamp curve saturates
  // Exposure multiplies first: 0.25 · 2 = 0.5.
  EXPECT_EQ(display_byte(0.25, ToneMap{2.0, ToneCurve::clamp}), 188);
  // Reinhard: 1 → 1/2 → 188; 3 → 3/4 → 0.88075 · 255 = 224.59.
  EXPECT_EQ(display_byte(1.0, ToneMap{1.0, ToneCurve::reinhard}), 188);
  EXPECT_EQ(display_byte(3.0, ToneMap{1.0, ToneCurve::reinhard}), 225);
}

TEST(ToneCurve, ClampAndReinhard) {
  EXPECT_EQ(apply_tone_curve(0.3, ToneCurve::clamp), 0.3);
  EXPECT_EQ(apply_tone_curve(1.5, ToneCurve::clamp), 1.0);
  EXPECT_EQ(apply_tone_curve(-0.1, ToneCurve::clamp), 0.0);
  EXPECT_DOUBLE_EQ(apply_tone_curve(0.25, ToneCurve::reinhard), 0.2);
  EXPECT_DOUBLE_EQ(apply_tone_curve(9.0, ToneCurve::reinhard), 0.9);
  EXPECT_EQ(apply_tone_curve(-2.0, ToneCurve::reinhard), 0.0);
  EXPECT_EQ(apply_tone_curve(std::numeric_limits<double>::infinity(), ToneCurve::reinhard), 1.0);
  // Reinhard is monotonic and stays below white for every finite value.
  double previous = 0.0;
  for (double x = 0.01; x < 1e6; x *= 1.7) {
    const double y = apply_tone_curve(x, ToneCurve::reinhard);
    EXPECT_GT(y, previous);
    EXPECT_LT(y, 1.0);
    previous = y;
  }
}

TEST(ToneMap, RefusesNaNAndBadExposure) {
  EXPECT_THROW(display_byte(std::nan(""), ToneMap{}), std::invalid_argument);
  EXPECT_THROW(display_byte(0.5, ToneMap{0.0, ToneCurve::clamp}), std::invalid_argument);
  EXPECT_THROW(display_byte(0.5, ToneMap{-1.0, ToneCurve::clamp}), std::invalid_argument);
  EXPECT_THROW(display_byte(0.5, ToneMap{std::numeric_limits<double>::infinity(), ToneCurve::clamp}), std::invalid_argument);
}

TEST(ToneMap, NamesItselfForReports) {
  EXPECT_EQ(to_string(ToneMap{1.25, ToneCurve::clamp}), "exposure 1.25, clamp");
  EXPECT_EQ(to_string(ToneMap{0.5, ToneCurve::reinhard}), "exposure 0.5, reinhard");
}

}  // namespace
}  // namespace radbake::image
