// Linear RGB half-float OpenEXR (OpenEXR 3's RGBA interface), encoded in memory so the file itself
// is written atomically like every other output.
#include <half.h>
#include <ImfHeader.h>
#include <ImfRgbaFile.h>
#include <ImfStdIO.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "image/image.h"
#include "image/image_shape.h"
#include "io/atomic_file.h"

namespace radbake::image {

namespace {

half to_half(float value, std::size_t index, int width) {
  const half h(value);
  if (h.isNan() || h.isInfinity()) {
    const std::size_t pixel = index / 3;
    throw std::invalid_argument("EXR: pixel (" + std::to_string(pixel % static_cast<std::size_t>(width)) + ", " +
                                std::to_string(pixel / static_cast<std::size_t>(width)) + ") holds " +
                                std::to_string(value) + ", which half precision cannot store (|x| < 65520)");
  }
  return h;
}

}  // namespace

std::vector<std::uint8_t> encode_exr(const LinearImage& image) {
  require_well_formed(image, "EXR");
  std::vector<Imf::Rgba> pixels(static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height));
  for (std::size_t p = 0; p < pixels.size(); ++p) {
    pixels[p].r = to_half(image.rgb[3 * p], 3 * p, image.width);
    pixels[p].g = to_half(image.rgb[3 * p + 1], 3 * p + 1, image.width);
    pixels[p].b = to_half(image.rgb[3 * p + 2], 3 * p + 2, image.width);
    pixels[p].a = half(1.0f);
  }
  try {
    Imf::StdOSStream stream;
    {
      // The file is complete (offset table patched) only once the writer is destroyed.
      Imf::RgbaOutputFile file(stream, Imf::Header(image.width, image.height), Imf::WRITE_RGB);
      file.setFrameBuffer(pixels.data(), 1, static_cast<std::size_t>(image.width));
      file.writePixels(image.height);
    }
    const std::string bytes = stream.str();
    return {bytes.begin(), bytes.end()};
  } catch (const std::exception& error) {
    throw std::runtime_error(std::string("EXR encoding failed: ") + error.what());
  }
}

void write_exr(const std::filesystem::path& path, const LinearImage& image) {
  std::vector<std::uint8_t> bytes;
  try {
    bytes = encode_exr(image);
  } catch (const std::exception& error) {
    throw std::runtime_error("cannot write " + path.string() + ": " + error.what());
  }
  write_file_atomically(path, [&](std::ostream& out) {
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  });
}

LinearImage read_exr(const std::filesystem::path& path) {
  try {
    Imf::RgbaInputFile file(path.c_str());
    const Imath::Box2i window = file.dataWindow();
    const int width = window.max.x - window.min.x + 1;
    const int height = window.max.y - window.min.y + 1;
    std::vector<Imf::Rgba> pixels(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
    // The frame buffer is addressed in data-window coordinates: shift its base so (min.x, min.y) is pixel 0.
    const std::ptrdiff_t origin = static_cast<std::ptrdiff_t>(window.min.x) +
                                  static_cast<std::ptrdiff_t>(window.min.y) * static_cast<std::ptrdiff_t>(width);
    file.setFrameBuffer(pixels.data() - origin, 1, static_cast<std::size_t>(width));
    file.readPixels(window.min.y, window.max.y);
    LinearImage image(width, height);
    for (std::size_t p = 0; p < pixels.size(); ++p) {
      image.rgb[3 * p] = pixels[p].r;
      image.rgb[3 * p + 1] = pixels[p].g;
      image.rgb[3 * p + 2] = pixels[p].b;
    }
    return image;
  } catch (const std::exception& error) {
    throw std::runtime_error("cannot read EXR " + path.string() + ": " + error.what());
  }
}

}  // namespace radbake::image
