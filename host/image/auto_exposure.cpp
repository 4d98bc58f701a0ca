#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "image/image.h"

namespace radbake::image {

double auto_exposure(const LinearImage& image, double percentile, double white) {
  if (!(percentile > 0.0 && percentile <= 1.0))
    throw std::invalid_argument("auto exposure: percentile must be in (0, 1], not " + std::to_string(percentile));
  if (!(white > 0.0) || !std::isfinite(white))
    throw std::invalid_argument("auto exposure: white must be finite and > 0, not " + std::to_string(white));

  std::vector<double> luminance;
  luminance.reserve(image.rgb.size() / 3);
  for (std::size_t k = 0; k + 2 < image.rgb.size(); k += 3) {
    const double r = image.rgb[k], g = image.rgb[k + 1], b = image.rgb[k + 2];
    if (r == 0.0 && g == 0.0 && b == 0.0) continue;  // background: would drag the percentile to black
    const double y = 0.2126 * r + 0.7152 * g + 0.0722 * b;
    if (std::isfinite(y)) luminance.push_back(y);
  }
  if (luminance.empty()) return 1.0;

  // Nearest rank: the ⌈p·n⌉-th smallest, so p = 1 is the brightest pixel.
  const auto n = static_cast<double>(luminance.size());
  const auto rank = static_cast<std::size_t>(std::clamp(std::ceil(percentile * n), 1.0, n)) - 1;
  std::nth_element(luminance.begin(), luminance.begin() + static_cast<std::ptrdiff_t>(rank), luminance.end());
  const double level = luminance[rank];
  return level > 0.0 ? white / level : 1.0;
}

}  // namespace radbake::image
