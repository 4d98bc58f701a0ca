#include <cmath>
#include <filesystem>
#include <stdexcept>

#include <gtest/gtest.h>

#include "image/image.h"
#include "test_support.h"

namespace radbake::image {
namespace {

using scene::testing::fresh_temp_dir;

// Half precision: 10 stored mantissa bits, round to nearest, so a normal value (|x| ≥ 2^-14) comes
// back within half a unit in the last place, 2^-11 relative; below that the spacing is the
// subnormal step 2^-24, so within 2^-25 absolute.
double half_rounding_bound(double x) { return std::max(std::abs(x) * std::ldexp(1.0, -11), std::ldexp(1.0, -25)); }

TEST(Exr, RoundTripsWithinHalfPrecision) {
  const int width = 37, height = 23;
  LinearImage image(width, height);
  // Values over the whole useful range: 1e-7 to 6e4, on a log scale, channels differing.
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const double t = static_cast<double>(y * width + x) / (width * height - 1);
      const double v = std::pow(10.0, -7.0 + t * 11.7);
      image.set(x, y, {static_cast<float>(v), static_cast<float>(v * 0.5), static_cast<float>(0.3 * t)});
    }
  const auto path = fresh_temp_dir() / "ramp.exr";
  write_exr(path, image);
  const LinearImage read = read_exr(path);
  ASSERT_EQ(read.width, width);
  ASSERT_EQ(read.height, height);
  double worst_ratio = 0.0;
  for (std::size_t k = 0; k < image.rgb.size(); ++k) {
    const double error = std::abs(static_cast<double>(read.rgb[k]) - static_cast<double>(image.rgb[k]));
    worst_ratio = std::max(worst_ratio, error / half_rounding_bound(static_cast<double>(image.rgb[k])));
    ASSERT_LE(error, half_rounding_bound(static_cast<double>(image.rgb[k]))) << "value " << k << ": " << image.rgb[k] << " read as " << read.rgb[k];
  }
  // The bound is tight: some value does use most of it (otherwise it was not half precision).
  EXPECT_GT(worst_ratio, 0.5);
}

TEST(Exr, ValuesHalfHoldsExactlyComeBackExactly) {
  LinearImage image(4, 1);
  image.set(0, 0, {0.0f, 1.0f, 0.5f});
  image.set(1, 0, {65504.0f, std::ldexp(1.0f, -24), -2.0f});  // half's largest, smallest subnormal
  image.set(2, 0, {0.71875f, 17.0f, 12.0f});
  image.set(3, 0, {0.0f, 0.0f, 0.0f});
  const auto path = fresh_temp_dir() / "exact.exr";
  write_exr(path, image);
  EXPECT_EQ(read_exr(path).rgb, image.rgb);
}

TEST(Exr, RefusesWhatHalfCannotStore) {
  LinearImage image(3, 2);
  image.set(1, 1, {0.0f, 70000.0f, 0.0f});
  try {
    encode_exr(image);
    FAIL() << "70000 stored as half";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("pixel (1, 1)"), std::string::npos) << error.what();
  }
  image.set(1, 1, {0.0f, 65519.0f, 0.0f});  // still rounds to 65504
  EXPECT_NO_THROW(encode_exr(image));
  image.set(0, 0, {std::nanf(""), 0.0f, 0.0f});
  EXPECT_THROW(encode_exr(image), std::invalid_argument);
  EXPECT_THROW(encode_exr(LinearImage()), std::invalid_argument);
}

TEST(Exr, AFailedWriteNamesThePathAndKeepsTheOldFile) {
  const auto dir = fresh_temp_dir();
  const auto path = dir / "keep.exr";
  LinearImage image(2, 2);
  image.set(0, 0, {1.0f, 2.0f, 3.0f});
  write_exr(path, image);
  LinearImage bad(2, 2);
  bad.set(0, 1, {1e9f, 0.0f, 0.0f});
  try {
    write_exr(path, bad);
    FAIL();
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find(path.string()), std::string::npos) << error.what();
  }
  EXPECT_EQ(read_exr(path).rgb, image.rgb);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator()), 1);
  EXPECT_THROW(write_exr(dir / "no-such-folder" / "x.exr", image), std::runtime_error);
}

TEST(Exr, ReadingAMissingOrDamagedFileNamesIt) {
  const auto dir = fresh_temp_dir();
  try {
    read_exr(dir / "missing.exr");
    FAIL();
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("missing.exr"), std::string::npos);
  }
  const auto damaged = scene::testing::write_file(dir, "damaged.exr", std::string("\x76\x2f\x31\x01\x02\x00\x00\x00junk", 12));
  EXPECT_THROW(read_exr(damaged), std::runtime_error);
}

}  // namespace
}  // namespace radbake::image
