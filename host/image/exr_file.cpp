// Linear RGB 32-bit float OpenEXR (OpenEXR 3's general interface), encoded in memory so the file
// itself is written atomically like every other output. Float, not half: a bake's radiosity is in
// the scene's own units, and emitters of 10^5 or more (the Cornell light in some files) are beyond
// half's 65504.
#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <ImfStdIO.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "image/image.h"
#include "image/image_shape.h"
#include "io/atomic_file.h"

namespace radbake::image {

namespace {

constexpr const char* kChannels[3] = {"R", "G", "B"};

void require_finite(const LinearImage& image) {
  for (std::size_t k = 0; k < image.rgb.size(); ++k)
    if (!std::isfinite(image.rgb[k])) {
      const std::size_t pixel = k / 3;
      throw std::invalid_argument("EXR: pixel (" + std::to_string(pixel % static_cast<std::size_t>(image.width)) + ", " +
                                  std::to_string(pixel / static_cast<std::size_t>(image.width)) + ") holds " +
                                  std::to_string(image.rgb[k]) + ", which is not a finite value");
    }
}

// The interleaved RGB floats as OpenEXR slices (x stride 3 floats, y stride one row).
Imf::FrameBuffer slices(float* base, int width) {
  Imf::FrameBuffer frame;
  const std::size_t x_stride = 3 * sizeof(float), y_stride = x_stride * static_cast<std::size_t>(width);
  for (int c = 0; c < 3; ++c)
    frame.insert(kChannels[c], Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(base + c), x_stride, y_stride));
  return frame;
}

}  // namespace

std::vector<std::uint8_t> encode_exr(const LinearImage& image) {
  require_well_formed(image, "EXR");
  require_finite(image);
  std::vector<float> pixels = image.rgb;  // the writer takes a mutable base
  try {
    Imf::Header header(image.width, image.height);
    for (const char* c : kChannels) header.channels().insert(c, Imf::Channel(Imf::FLOAT));
    Imf::StdOSStream stream;
    {
      // The file is complete (offset table patched) only once the writer is destroyed.
      Imf::OutputFile file(stream, header);
      file.setFrameBuffer(slices(pixels.data(), image.width));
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
    Imf::InputFile file(path.c_str());
    const Imath::Box2i window = file.header().dataWindow();
    const int width = window.max.x - window.min.x + 1;
    const int height = window.max.y - window.min.y + 1;
    LinearImage image(width, height);
    // The frame buffer is addressed in data-window coordinates: shift its base so (min.x, min.y) is pixel 0.
    const std::ptrdiff_t origin = 3 * (static_cast<std::ptrdiff_t>(window.min.x) +
                                       static_cast<std::ptrdiff_t>(window.min.y) * static_cast<std::ptrdiff_t>(width));
    file.setFrameBuffer(slices(image.rgb.data() - origin, width));  // missing channels read as 0
    file.readPixels(window.min.y, window.max.y);
    return image;
  } catch (const std::exception& error) {
    throw std::runtime_error("cannot read EXR " + path.string() + ": " + error.what());
  }
}

}  // namespace radbake::image
