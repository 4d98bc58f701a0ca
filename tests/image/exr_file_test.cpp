#include <cmath>
#include <limits>
#include <filesystem>
#include <stdexcept>

#include <gtest/gtest.h>

#include "image/image.h"
#include "test_support.h"

namespace radbake::image {
namespace {

using scene::testing::fresh_temp_dir;

// 32-bit float channels: whatever finite float goes in comes back bit for bit, over the whole range
// a bake can produce (emitters of 10^5 and more, radiosity of 10^-7).
TEST(Exr, RoundTripsEveryFiniteFloatExactly) {
  const int width = 37, height = 23;
  LinearImage image(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const double t = static_cast<double>(y * width + x) / (width * height - 1);
      const double v = std::pow(10.0, -30.0 + t * 60.0);  // 1e-30 .. 1e30
      image.set(x, y, {static_cast<float>(v), static_cast<float>(-v * 0.5), static_cast<float>(0.3 * t)});
    }
  image.set(0, 0, {3.4e38f, std::ldexp(1.0f, -149), 343981.25f});  // float's largest, smallest subnormal, a bright light
  const auto path = fresh_temp_dir() / "ramp.exr";
  write_exr(path, image);
  const LinearImage read = read_exr(path);
  ASSERT_EQ(read.width, width);
  ASSERT_EQ(read.height, height);
  EXPECT_EQ(read.rgb, image.rgb);
}

TEST(Exr, RefusesWhatIsNotFinite) {
  LinearImage image(3, 2);
  image.set(1, 1, {0.0f, std::numeric_limits<float>::infinity(), 0.0f});
  try {
    encode_exr(image);
    FAIL() << "infinity stored";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("pixel (1, 1)"), std::string::npos) << error.what();
  }
  image.set(1, 1, {0.0f, 1e30f, 0.0f});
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
  bad.set(0, 1, {std::nanf(""), 0.0f, 0.0f});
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
