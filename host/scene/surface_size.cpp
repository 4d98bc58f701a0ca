#include "scene/surface_size.h"

#include <algorithm>

#include <glm/glm.hpp>

namespace radbake::scene {

double longest_side(const std::vector<glm::dvec3>& points) {
  if (points.empty()) return 0.0;
  glm::dvec3 lo = points[0], hi = points[0];
  for (const glm::dvec3& p : points) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  const glm::dvec3 side = hi - lo;
  return std::max({side.x, side.y, side.z});
}

double surface_patch_size(const std::vector<glm::dvec3>& points, double patch_size, int min_pieces) {
  if (points.empty()) return patch_size;
  const double longest = longest_side(points);
  if (min_pieces <= 0 || longest <= 0.0) return patch_size;
  return std::min(patch_size, longest / min_pieces);
}

}  // namespace radbake::scene
