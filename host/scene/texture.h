// Albedo textures (OBJ/MTL map_Kd, glTF baseColorTexture): decoded once by stb_image (libstb-dev)
// into 8-bit sRGB texels, read as linear values through the sRGB transfer function. A material's
// reflectance is its Kd (or baseColorFactor) times the mean of the texels a patch covers
// (scene/patch_albedo.h).
//
// Texture coordinates here have their origin at the image's top-left corner, v growing down the
// rows (glTF's convention); the OBJ loader turns `vt`'s bottom-left origin into this (v → 1 − v).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

namespace radbake::scene {

// What a coordinate outside [0, 1) reads (glTF's sampler modes; OBJ repeats).
enum class Wrap { repeat, clamp, mirror };

struct Texture {
  std::string path;  // the file read (map_Kd's or the image URI's, beside the scene), or "images[N]" when embedded
  int width = 0, height = 0;
  std::vector<std::uint8_t> srgb;  // width × height × 3, rows from the top
  Wrap wrap_u = Wrap::repeat, wrap_v = Wrap::repeat;

  // Linear RGB of texel (x, y), both any integer: the wrap modes bring them into the image.
  glm::dvec3 texel(long long x, long long y) const;
  // The mean of every texel, linear.
  glm::dvec3 mean() const;
};

// The sRGB transfer function (IEC 61966-2-1) of an 8-bit value: linear in [0, 1].
double srgb_to_linear(std::uint8_t value);

// The largest texture decoded (8192 × 8192 texels: 192 MiB of 8-bit RGB); a larger one is a texture
// that cannot be read.
inline constexpr double kMaxTexels = 67108864.0;

// Decodes an encoded image (PNG, JPEG, BMP, TGA, ... as stb_image reads them). Returns nothing and
// sets *error to stb_image's reason when it cannot.
std::optional<Texture> decode_texture(const std::uint8_t* bytes, std::size_t size, std::string* error);
std::optional<Texture> read_texture_file(const std::string& file, std::string* error);

}  // namespace radbake::scene
