#include "scene/texture.h"

#include <array>
#include <climits>
#include <cmath>
#include <fstream>
#include <iterator>

#include <stb_image.h>

namespace radbake::scene {

namespace {

// A texel index of a texture `size` texels wide, any integer in: the wrap mode's index in [0, size).
long long wrapped(long long i, long long size, Wrap wrap) {
  switch (wrap) {
    case Wrap::clamp: return i < 0 ? 0 : (i >= size ? size - 1 : i);
    case Wrap::mirror: {
      const long long period = 2 * size, m = ((i % period) + period) % period;
      return m < size ? m : period - 1 - m;
    }
    case Wrap::repeat: break;
  }
  return ((i % size) + size) % size;
}

const std::array<double, 256>& srgb_table() {
  static const std::array<double, 256> table = [] {
    std::array<double, 256> t{};
    for (int v = 0; v < 256; ++v) {
      const double c = v / 255.0;
      t[static_cast<std::size_t>(v)] = c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
    }
    return t;
  }();
  return table;
}

}  // namespace

double srgb_to_linear(std::uint8_t value) { return srgb_table()[value]; }

glm::dvec3 Texture::texel(long long x, long long y) const {
  const auto i = static_cast<std::size_t>(wrapped(y, height, wrap_v) * width + wrapped(x, width, wrap_u)) * 3;
  const auto& t = srgb_table();
  return {t[srgb[i]], t[srgb[i + 1]], t[srgb[i + 2]]};
}

glm::dvec3 Texture::mean() const {
  glm::dvec3 sum(0.0);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) sum += texel(x, y);
  return sum / (static_cast<double>(width) * height);
}

std::optional<Texture> decode_texture(const std::uint8_t* bytes, std::size_t size, std::string* error) {
  if (size == 0 || size > static_cast<std::size_t>(INT_MAX)) {
    *error = size == 0 ? "the file is empty" : "the file is larger than stb_image reads";
    return std::nullopt;
  }
  int width = 0, height = 0, channels = 0;
  // Its size first: a few bytes of header can claim gigabytes of texels.
  if (stbi_info_from_memory(bytes, static_cast<int>(size), &width, &height, &channels) != 0 &&
      static_cast<double>(width) * height > kMaxTexels) {
    *error = std::to_string(width) + " x " + std::to_string(height) + " texels is more than the " +
             std::to_string(static_cast<long long>(kMaxTexels)) + " read";
    return std::nullopt;
  }
  stbi_uc* pixels = stbi_load_from_memory(bytes, static_cast<int>(size), &width, &height, &channels, 3);
  if (pixels == nullptr) {
    const char* reason = stbi_failure_reason();
    *error = std::string("stb_image cannot decode it (") + (reason != nullptr ? reason : "no reason given") + ")";
    return std::nullopt;
  }
  Texture t;
  t.width = width;
  t.height = height;
  t.srgb.assign(pixels, pixels + static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3);
  stbi_image_free(pixels);
  return t;
}

std::optional<Texture> read_texture_file(const std::string& file, std::string* error) {
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    *error = "the file cannot be opened";
    return std::nullopt;
  }
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return decode_texture(bytes.data(), bytes.size(), error);
}

}  // namespace radbake::scene
