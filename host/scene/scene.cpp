#include "scene/scene.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/glm.hpp>

namespace radbake::scene {

bool Material::occluder_only() const { return reflectance == glm::dvec3(0.0) && emission == glm::dvec3(0.0); }

bool Material::grey() const {
  return reflectance.x == reflectance.y && reflectance.y == reflectance.z && emission.x == emission.y && emission.y == emission.z;
}

Bounds Scene::bounds() const {
  constexpr double inf = std::numeric_limits<double>::infinity();
  Bounds b{glm::dvec3(inf), glm::dvec3(-inf)};
  bool any = false;
  for (const Surface& surface : surfaces) {
    for (const Face& face : surface.faces) {
      for (int v : face.vertices) {
        b.min = glm::min(b.min, positions[static_cast<std::size_t>(v)]);
        b.max = glm::max(b.max, positions[static_cast<std::size_t>(v)]);
        any = true;
      }
    }
  }
  return any ? b : Bounds{};
}

double Scene::mesh_scale() const {
  const Bounds b = bounds();
  const glm::dvec3 s = b.max - b.min;
  return std::sqrt((s.x * s.y + s.y * s.z + s.z * s.x) / 3.0);
}

double Scene::extent() const {
  const Bounds b = bounds();
  const glm::dvec3 size = b.max - b.min;
  return std::max({size.x, size.y, size.z});
}

}  // namespace radbake::scene
