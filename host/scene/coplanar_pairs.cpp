#include "scene/coplanar_pairs.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include <glm/glm.hpp>

namespace radbake::scene {

namespace {

struct Box {
  glm::dvec3 min{std::numeric_limits<double>::infinity()};
  glm::dvec3 max{-std::numeric_limits<double>::infinity()};
};

// Every vertex of `b` within `tolerance` of a's plane.
bool on_plane_of(const PlanarFace& a, const PlanarFace& b, const std::vector<glm::dvec3>& positions, double tolerance) {
  const glm::dvec3 origin = positions[static_cast<std::size_t>(a.vertices[0])];
  for (int v : b.vertices) {
    if (std::abs(glm::dot(positions[static_cast<std::size_t>(v)] - origin, a.normal)) > tolerance) return false;
  }
  return true;
}

}  // namespace

std::vector<std::pair<int, int>> coplanar_pairs(const std::vector<PlanarFace>& faces, const std::vector<glm::dvec3>& positions,
                                                double tolerance) {
  std::vector<Box> boxes(faces.size());
  for (std::size_t i = 0; i < faces.size(); ++i) {
    for (int v : faces[i].vertices) {
      boxes[i].min = glm::min(boxes[i].min, positions[static_cast<std::size_t>(v)] - tolerance);
      boxes[i].max = glm::max(boxes[i].max, positions[static_cast<std::size_t>(v)] + tolerance);
    }
  }
  std::vector<int> order(faces.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return boxes[static_cast<std::size_t>(a)].min.x < boxes[static_cast<std::size_t>(b)].min.x; });

  // Normals within about 0.1° of parallel (or antiparallel); then every vertex on the other's plane.
  constexpr double parallel = 1.0 - 1e-6;
  std::vector<std::pair<int, int>> pairs;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const auto i = static_cast<std::size_t>(order[k]);
    if (faces[i].dropped) continue;
    for (std::size_t m = k + 1; m < order.size(); ++m) {
      const auto j = static_cast<std::size_t>(order[m]);
      if (boxes[j].min.x > boxes[i].max.x) break;
      if (faces[j].dropped) continue;
      if (boxes[j].min.y > boxes[i].max.y || boxes[i].min.y > boxes[j].max.y) continue;
      if (boxes[j].min.z > boxes[i].max.z || boxes[i].min.z > boxes[j].max.z) continue;
      if (std::abs(glm::dot(faces[i].normal, faces[j].normal)) < parallel) continue;
      if (!on_plane_of(faces[i], faces[j], positions, tolerance) || !on_plane_of(faces[j], faces[i], positions, tolerance)) {
        continue;
      }
      pairs.emplace_back(std::min(order[k], order[m]), std::max(order[k], order[m]));
    }
  }
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

}  // namespace radbake::scene
