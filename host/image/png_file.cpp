// 8-bit sRGB PNG through libpng's simplified API (png_image_*), which reports errors in a message
// instead of longjmp-ing through C++ frames, and marks 8-bit non-linear data with an sRGB chunk.
#include <png.h>

#include <stdexcept>
#include <string>

#include "image/image.h"
#include "image/image_shape.h"
#include "io/atomic_file.h"

namespace radbake::image {

namespace {

// png_image owns libpng state between begin_read and finish_read; free it on every path.
struct PngImage {
  png_image image{};
  PngImage() { image.version = PNG_IMAGE_VERSION; }
  ~PngImage() { png_image_free(&image); }
  PngImage(const PngImage&) = delete;
  PngImage& operator=(const PngImage&) = delete;
};

}  // namespace

std::vector<std::uint8_t> encode_png_srgb(const LinearImage& image, const ToneMap& tone) {
  require_well_formed(image, "PNG");
  std::vector<std::uint8_t> pixels(image.rgb.size());
  for (std::size_t k = 0; k < pixels.size(); ++k) {
    try {
      pixels[k] = display_byte(image.rgb[k], tone);
    } catch (const std::invalid_argument& error) {
      const std::size_t pixel = k / 3;
      throw std::invalid_argument("PNG: pixel (" + std::to_string(pixel % static_cast<std::size_t>(image.width)) + ", " +
                                  std::to_string(pixel / static_cast<std::size_t>(image.width)) + "): " + error.what());
    }
  }

  PngImage png;
  png.image.width = static_cast<png_uint_32>(image.width);
  png.image.height = static_cast<png_uint_32>(image.height);
  png.image.format = PNG_FORMAT_RGB;
  // Two passes: the first asks how many bytes the file takes, the second writes them.
  png_alloc_size_t size = 0;
  if (!png_image_write_to_memory(&png.image, nullptr, &size, 0, pixels.data(), 0, nullptr))
    throw std::runtime_error(std::string("PNG encoding failed: ") + png.image.message);
  std::vector<std::uint8_t> bytes(size);
  if (!png_image_write_to_memory(&png.image, bytes.data(), &size, 0, pixels.data(), 0, nullptr))
    throw std::runtime_error(std::string("PNG encoding failed: ") + png.image.message);
  bytes.resize(size);
  return bytes;
}

void write_png_srgb(const std::filesystem::path& path, const LinearImage& image, const ToneMap& tone) {
  std::vector<std::uint8_t> bytes;
  try {
    bytes = encode_png_srgb(image, tone);
  } catch (const std::exception& error) {
    throw std::runtime_error("cannot write " + path.string() + ": " + error.what());
  }
  write_file_atomically(path, [&](std::ostream& out) {
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  });
}

Srgb8Image read_png(const std::filesystem::path& path) {
  PngImage png;
  if (!png_image_begin_read_from_file(&png.image, path.c_str()))
    throw std::runtime_error("cannot read PNG " + path.string() + ": " + png.image.message);
  png.image.format = PNG_FORMAT_RGB;  // converts grey, palette and alpha files to 8-bit RGB
  Srgb8Image result;
  result.width = static_cast<int>(png.image.width);
  result.height = static_cast<int>(png.image.height);
  result.rgb.resize(PNG_IMAGE_SIZE(png.image));
  if (!png_image_finish_read(&png.image, nullptr, result.rgb.data(), 0, nullptr))
    throw std::runtime_error("cannot read PNG " + path.string() + ": " + png.image.message);
  return result;
}

}  // namespace radbake::image
