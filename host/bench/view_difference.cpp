#include "bench/view_difference.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "bench/field_error.h"

namespace radbake::bench {

namespace {

std::string size_text(const image::LinearImage& i) { return std::to_string(i.width) + "x" + std::to_string(i.height); }

void check_shapes(const image::LinearImage& view, const image::LinearImage& reference, const PixelMask& compared) {
  if (view.width != reference.width || view.height != reference.height)
    throw std::invalid_argument("view difference: the view is " + size_text(view) + ", the reference " + size_text(reference));
  if (compared.size() != static_cast<std::size_t>(reference.width) * static_cast<std::size_t>(reference.height))
    throw std::invalid_argument("view difference: a mask of " + std::to_string(compared.size()) + " pixels for a " +
                                size_text(reference) + " image");
}

// L̄: the reference's mean luminance over the compared pixels.
double compared_mean(const image::LinearImage& reference, const PixelMask& compared) {
  double sum = 0;
  std::size_t n = 0;
  for (int y = 0; y < reference.height; ++y)
    for (int x = 0; x < reference.width; ++x)
      if (compared[static_cast<std::size_t>(y) * static_cast<std::size_t>(reference.width) + static_cast<std::size_t>(x)]) {
        sum += luminance(reference.at(x, y));
        ++n;
      }
  const double mean = n ? sum / static_cast<double>(n) : 0;
  if (!(mean > 0))
    throw std::invalid_argument("view difference: the compared pixels of the reference are black (" + std::to_string(n) +
                                " pixels)");
  return mean;
}

}  // namespace

double luminance(glm::vec3 rgb) {
  const glm::dvec3 c(rgb);
  return 0.2126 * c.x + 0.7152 * c.y + 0.0722 * c.z;
}

ViewDifference view_difference(const image::LinearImage& view, const image::LinearImage& reference, const PixelMask& compared) {
  check_shapes(view, reference, compared);
  const double mean = compared_mean(reference, compared);
  double squares = 0;
  std::vector<double> relative;
  for (int y = 0; y < reference.height; ++y)
    for (int x = 0; x < reference.width; ++x) {
      if (!compared[static_cast<std::size_t>(y) * static_cast<std::size_t>(reference.width) + static_cast<std::size_t>(x)])
        continue;
      const double ref = luminance(reference.at(x, y));
      const double d = luminance(view.at(x, y)) - ref;
      squares += d * d;
      relative.push_back(std::abs(d) / std::max(ref, kDarkFraction * mean));
    }
  ViewDifference out;
  out.pixels = relative.size();
  out.rms = std::sqrt(squares / static_cast<double>(out.pixels)) / mean;
  // Nearest rank: the ⌈0.99·n⌉-th smallest.
  const std::size_t rank = static_cast<std::size_t>(std::ceil(0.99 * static_cast<double>(out.pixels)));
  std::nth_element(relative.begin(), relative.begin() + static_cast<std::ptrdiff_t>(rank - 1), relative.end());
  out.p99 = relative[rank - 1];
  return out;
}

image::LinearImage difference_picture(const image::LinearImage& view, const image::LinearImage& reference,
                                      const PixelMask& compared) {
  check_shapes(view, reference, compared);
  const double mean = compared_mean(reference, compared);
  image::LinearImage picture(reference.width, reference.height);
  for (int y = 0; y < reference.height; ++y)
    for (int x = 0; x < reference.width; ++x) {
      if (!compared[static_cast<std::size_t>(y) * static_cast<std::size_t>(reference.width) + static_cast<std::size_t>(x)])
        continue;
      const double s = std::clamp((luminance(view.at(x, y)) - luminance(reference.at(x, y))) / mean / kDifferencePictureRange,
                                  -1.0, 1.0);
      // Brighter: take blue and green away (towards red); darker: take red and green away.
      const float fade = static_cast<float>(1 - std::abs(s));
      picture.set(x, y, s >= 0 ? glm::vec3{1.0f, fade, fade} : glm::vec3{fade, fade, 1.0f});
    }
  return picture;
}

}  // namespace radbake::bench
