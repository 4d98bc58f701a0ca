#include "formfactor/raycast/polygon_sampler.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include <glm/geometric.hpp>

namespace radbake::formfactor::raycast {

PolygonSampler::PolygonSampler(std::span<const glm::dvec3> polygon) {
  if (polygon.empty()) return;
  origin_ = polygon[0];
  if (polygon.size() == 4) {
    // Opposite sides equal: v0 + v2 = v1 + v3, to rounding of the polygon's size.
    const double size = glm::length(polygon[2] - polygon[0]) + glm::length(polygon[3] - polygon[1]);
    if (glm::length(polygon[0] + polygon[2] - polygon[1] - polygon[3]) <= 1e-12 * size) {
      parallelogram_ = true;
      u_ = polygon[1] - polygon[0];
      v_ = polygon[3] - polygon[0];
      return;
    }
  }
  double total = 0.0;
  for (std::size_t k = 1; k + 1 < polygon.size(); ++k) {
    fan_.push_back({polygon[0], polygon[k], polygon[k + 1]});
    total += glm::length(glm::cross(polygon[k] - polygon[0], polygon[k + 1] - polygon[0]));
    cumulative_.push_back(total);
  }
  if (total > 0.0)
    for (double& c : cumulative_) c /= total;
  else fan_.clear();
}

glm::dvec3 PolygonSampler::point(double s, double t) const {
  if (parallelogram_) return origin_ + s * u_ + t * v_;
  if (fan_.empty()) return origin_;
  // The triangle whose share of [0, 1) holds s, and s rescaled to [0, 1) within it.
  const std::size_t k = std::min<std::size_t>(
      static_cast<std::size_t>(std::upper_bound(cumulative_.begin(), cumulative_.end(), s) - cumulative_.begin()),
      fan_.size() - 1);
  const double lo = k == 0 ? 0.0 : cumulative_[k - 1];
  const double width = cumulative_[k] - lo;
  const double local = width > 0.0 ? std::clamp((s - lo) / width, 0.0, 1.0) : 0.0;
  const double r = std::sqrt(local);
  const Triangle& tri = fan_[k];
  return (1.0 - r) * tri.a + r * (1.0 - t) * tri.b + r * t * tri.c;
}

}  // namespace radbake::formfactor::raycast
