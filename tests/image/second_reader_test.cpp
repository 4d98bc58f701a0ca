// Files this library writes, read by programs that share no code with it: pngcheck (its own PNG
// parser and CRC check) and exrheader (OpenEXR's header dump; it re-reads what OpenEXR wrote, so
// it checks the file's structure, while the pixel round trip is exr_file_test's).
#include <sys/wait.h>

#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "image/image.h"
#include "test_support.h"

namespace radbake::image {
namespace {

using scene::testing::fresh_temp_dir;

// The reader printed this text somewhere (plain search: the checks are of fixed phrases).
bool says(const std::string& output, const std::string& text) { return output.find(text) != std::string::npos; }

struct CommandResult {
  int status = -1;
  std::string output;
};

CommandResult run(const std::string& command) {
  CommandResult result;
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return result;
  char buffer[4096];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) result.output.append(buffer, n);
  const int raw = ::pclose(pipe);
  result.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return result;
}

LinearImage gradient(int width, int height) {
  LinearImage image(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      image.set(x, y,
                {static_cast<float>(x) / static_cast<float>(width), static_cast<float>(y) / static_cast<float>(height), 0.25f});
  return image;
}

TEST(SecondReader, PngcheckAcceptsTheFileAndSeesItsSizeAndSrgbChunk) {
  const auto path = fresh_temp_dir() / "gradient.png";
  write_png_srgb(path, gradient(37, 11), ToneMap{});
  const CommandResult check = run(std::string(RADBAKE_PNGCHECK) + " -v '" + path.string() + "'");
  EXPECT_EQ(check.status, 0) << check.output;
  EXPECT_TRUE(says(check.output, "37 x 11 image, 24-bit RGB")) << check.output;
  EXPECT_TRUE(says(check.output, "chunk sRGB")) << check.output;
  EXPECT_TRUE(says(check.output, "No errors detected")) << check.output;
}

TEST(SecondReader, PngcheckRejectsADamagedFile) {
  // The check must be able to fail: flip one byte of the image data and the CRC no longer matches.
  const auto dir = fresh_temp_dir();
  const auto bytes = encode_png_srgb(gradient(16, 16), ToneMap{});
  std::string text(bytes.begin(), bytes.end());
  text[text.find("IDAT") + 8] ^= 0x55;
  const auto path = scene::testing::write_file(dir, "damaged.png", text);
  const CommandResult check = run(std::string(RADBAKE_PNGCHECK) + " -v '" + path.string() + "'");
  EXPECT_NE(check.status, 0) << check.output;
}

TEST(SecondReader, ExrheaderSeesThreeFloatChannelsAndTheDataWindow) {
  const auto path = fresh_temp_dir() / "gradient.exr";
  write_exr(path, gradient(37, 11));
  const CommandResult check = run(std::string(RADBAKE_EXRHEADER) + " '" + path.string() + "'");
  EXPECT_EQ(check.status, 0) << check.output;
  for (const char* channel : {"B", "G", "R"})
    EXPECT_TRUE(says(check.output, std::string(" ") + channel + ", 32-bit floating-point")) << check.output;
  EXPECT_FALSE(says(check.output, " A, ")) << check.output;
  EXPECT_TRUE(says(check.output, "dataWindow (type box2i): (0 0) - (36 10)")) << check.output;
}

}  // namespace
}  // namespace radbake::image
