// A linear-light RGB image and the two files people read it from: an 8-bit sRGB PNG (tone-mapped at
// a stated exposure) and a linear 32-bit float OpenEXR. Both writers replace the file atomically.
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

// The display mapping of one channel, step by step (encode_png_srgb applies it to every channel):
// the curve takes an exposed linear value to [0, 1] (clamp: min(max(x, 0), 1); reinhard:
// x / (1 + x) for x ≥ 0, 0 below); srgb_encode is the IEC 61966-2-1 transfer function on [0, 1];
// display_byte rounds the encoded value × 255 to the nearest integer. Exposure must be finite and
// > 0 and the value not NaN, or std::invalid_argument.
double apply_tone_curve(double exposed, ToneCurve curve);
double srgb_encode(double linear);
std::uint8_t display_byte(double linear, const ToneMap& tone);

// An exposure that maps a high percentile of the image's luminance (ignoring empty pixels) to
// `white`, so a bake is neither black nor blown out whatever its emission scale.
// Luminance is Rec. 709 (0.2126 R + 0.7152 G + 0.0722 B); empty means all three channels zero
// (background texels of an atlas); non-finite pixels are ignored too. The percentile is the nearest
// rank (the ⌈p·n⌉-th smallest); `white` is reached before the curve. No pixel with a positive
// percentile luminance: 1.0. percentile outside (0, 1] or white ≤ 0: std::invalid_argument.
double auto_exposure(const LinearImage& image, double percentile = 0.99, double white = 0.9);

// PNG bytes (8-bit RGB, sRGB chunk), e.g. to embed in a .glb.
// An empty image (width or height 0) or rgb of the wrong size: std::invalid_argument.
std::vector<std::uint8_t> encode_png_srgb(const LinearImage& image, const ToneMap& tone);

// Throw std::runtime_error naming the path on any failure; the old file, if any, is untouched.
void write_png_srgb(const std::filesystem::path& path, const LinearImage& image, const ToneMap& tone);
void write_exr(const std::filesystem::path& path, const LinearImage& image);  // RGB float, linear

// EXR bytes (RGB 32-bit float, ZIP compression, linear), what write_exr writes: every finite float
// comes back exactly. A NaN or infinity is refused with std::invalid_argument naming the pixel.
std::vector<std::uint8_t> encode_exr(const LinearImage& image);

// Readers, for tests and for re-reading a bake. Throw std::runtime_error naming the path.
LinearImage read_exr(const std::filesystem::path& path);
struct Srgb8Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;
};
Srgb8Image read_png(const std::filesystem::path& path);

}  // namespace radbake::image
