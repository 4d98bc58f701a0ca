// A linear-light RGB image and the two files people read it from: an 8-bit sRGB PNG (tone-mapped at
// a stated exposure) and a linear half-float OpenEXR. Both writers replace the file atomically.
//
// (Interface fixed up front so the lightmap baker, the view renderer and the glTF exporter can be
// written side by side; host/image/*.cpp implement it.)
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

namespace radbake::image {

// Row-major, top row first, 3 floats per pixel, linear radiosity in the scene's units.
struct LinearImage {
  int width = 0;
  int height = 0;
  std::vector<float> rgb;  // width · height · 3

  LinearImage() = default;
  LinearImage(int w, int h) : width(w), height(h), rgb(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 3, 0.0f) {}
  glm::vec3 at(int x, int y) const {
    const std::size_t k = (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 3;
    return {rgb[k], rgb[k + 1], rgb[k + 2]};
  }
  void set(int x, int y, glm::vec3 c) {
    const std::size_t k = (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 3;
    rgb[k] = c.x, rgb[k + 1] = c.y, rgb[k + 2] = c.z;
  }
};

// Linear value → display: multiply by exposure, apply the curve, encode sRGB, round to 8 bits.
enum class ToneCurve { clamp, reinhard };
struct ToneMap {
  double exposure = 1.0;
  ToneCurve curve = ToneCurve::clamp;
};
std::string to_string(const ToneMap& t);  // "exposure 1.25, clamp" for reports

// An exposure that maps a high percentile of the image's luminance (ignoring empty pixels) to
// `white`, so a bake is neither black nor blown out whatever its emission scale.
double auto_exposure(const LinearImage& image, double percentile = 0.99, double white = 0.9);

// PNG bytes (8-bit RGB, sRGB chunk), e.g. to embed in a .glb.
std::vector<std::uint8_t> encode_png_srgb(const LinearImage& image, const ToneMap& tone);

// Throw std::runtime_error naming the path on any failure; the old file, if any, is untouched.
void write_png_srgb(const std::filesystem::path& path, const LinearImage& image, const ToneMap& tone);
void write_exr(const std::filesystem::path& path, const LinearImage& image);  // RGB half, linear

// Readers, for tests and for re-reading a bake.
LinearImage read_exr(const std::filesystem::path& path);
struct Srgb8Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;
};
Srgb8Image read_png(const std::filesystem::path& path);

}  // namespace radbake::image
