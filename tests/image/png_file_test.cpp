#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <gtest/gtest.h>

#include "image/image.h"
#include "test_support.h"

namespace radbake::image {
namespace {

using scene::testing::fresh_temp_dir;

TEST(Png, WritesTheDisplayBytesOfEveryPixel) {
  // 3 × 2, each pixel distinct, so a row/column swap or channel swap shows.
  LinearImage image(3, 2);
  image.set(0, 0, {0.5f, 0.0f, 1.0f});
  image.set(1, 0, {0.0031308f, 0.18f, 2.0f});
  image.set(2, 0, {0.25f, 0.25f, 0.25f});
  image.set(0, 1, {1.0f, 0.5f, 0.0f});
  image.set(1, 1, {0.0f, 0.0f, 0.0f});
  image.set(2, 1, {-1.0f, 0.002f, 0.5f});
  const auto path = fresh_temp_dir() / "pixels.png";
  write_png_srgb(path, image, ToneMap{});
  const Srgb8Image read = read_png(path);
  ASSERT_EQ(read.width, 3);
  ASSERT_EQ(read.height, 2);
  // 0.002 → 12.92 · 0.002 · 255 = 6.59 → 7.
  const std::vector<std::uint8_t> expected = {188, 0, 255, 10, 118, 255, 137, 137, 137, 255, 188, 0, 0, 0, 0, 0, 7, 188};
  EXPECT_EQ(read.rgb, expected);
}

TEST(Png, ExposureAppliesBeforeEncoding) {
  LinearImage image(1, 1);
  image.set(0, 0, {0.125f, 0.25f, 0.5f});
  const auto bytes = encode_png_srgb(image, ToneMap{2.0, ToneCurve::clamp});
  const auto path = fresh_temp_dir() / "exposed.png";
  {
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  }
  // 0.25 → 137, 0.5 → 188, 1.0 → 255.
  EXPECT_EQ(read_png(path).rgb, (std::vector<std::uint8_t>{137, 188, 255}));
}

TEST(Png, RefusesMalformedImagesAndNamesTheBadPixel) {
  EXPECT_THROW(encode_png_srgb(LinearImage(), ToneMap{}), std::invalid_argument);
  LinearImage short_pixels(2, 2);
  short_pixels.rgb.pop_back();
  EXPECT_THROW(encode_png_srgb(short_pixels, ToneMap{}), std::invalid_argument);
  LinearImage nan(4, 3);
  nan.set(2, 1, {0.0f, std::nanf(""), 0.0f});
  try {
    encode_png_srgb(nan, ToneMap{});
    FAIL() << "NaN accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("pixel (2, 1)"), std::string::npos) << error.what();
  }
}

TEST(Png, AFailedWriteNamesThePathAndKeepsTheOldFile) {
  const auto dir = fresh_temp_dir();
  const auto path = dir / "keep.png";
  LinearImage image(2, 2);
  write_png_srgb(path, image, ToneMap{});
  const auto before = std::filesystem::file_size(path);
  LinearImage bad(2, 2);
  bad.set(1, 1, {std::nanf(""), 0.0f, 0.0f});
  try {
    write_png_srgb(path, bad, ToneMap{});
    FAIL() << "NaN written";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find(path.string()), std::string::npos) << error.what();
  }
  EXPECT_EQ(std::filesystem::file_size(path), before);
  EXPECT_EQ(read_png(path).rgb, std::vector<std::uint8_t>(12, 0));
  // Only the file itself is in the folder: no temporary left behind.
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator()), 1);
  EXPECT_THROW(write_png_srgb(dir / "no-such-folder" / "x.png", image, ToneMap{}), std::runtime_error);
}

TEST(Png, ReadingAMissingOrDamagedFileNamesIt) {
  const auto dir = fresh_temp_dir();
  try {
    read_png(dir / "missing.png");
    FAIL();
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("missing.png"), std::string::npos);
  }
  const auto damaged = scene::testing::write_file(dir, "damaged.png", "\x89PNG\r\n\x1a\nnot really");
  EXPECT_THROW(read_png(damaged), std::runtime_error);
}

}  // namespace
}  // namespace radbake::image
