// Hand-built meshes for the render tests: each quad its own one-patch surface.
#pragma once

#include <array>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "scene/mesher.h"
#include "scene/scene.h"

namespace radbake::render::testing {

// Quads given counter-clockwise from their front; patch k is surface k.
inline scene::PatchMesh quads(const std::vector<std::array<glm::dvec3, 4>>& corners) {
  scene::PatchMesh mesh;
  for (std::size_t k = 0; k < corners.size(); ++k) {
    scene::Patch p;
    p.vertex_count = 4;
    p.surface = static_cast<int>(k);
    for (int j = 0; j < 4; ++j) {
      p.vertices[static_cast<std::size_t>(j)] = static_cast<int>(mesh.positions.size());
      mesh.positions.push_back(corners[k][static_cast<std::size_t>(j)]);
      mesh.vertex_surface.push_back(p.surface);
    }
    const auto& c = corners[k];
    const glm::dvec3 n = glm::cross(c[1] - c[0], c[2] - c[0]) + glm::cross(c[2] - c[0], c[3] - c[0]);
    p.area = 0.5 * glm::length(n);
    p.normal = glm::normalize(n);
    p.centroid = 0.25 * (c[0] + c[1] + c[2] + c[3]);
    mesh.patches.push_back(p);
  }
  return mesh;
}

// A scene naming the mesh's surfaces "s0", "s1", … (for messages).
inline scene::Scene scene_for(const scene::PatchMesh& mesh, int surfaces) {
  scene::Scene s;
  s.positions = mesh.positions;
  for (int k = 0; k < surfaces; ++k) {
    scene::Surface surface;
    surface.name = "s";
    surface.name += std::to_string(k);
    s.surfaces.push_back(surface);
  }
  return s;
}

}  // namespace radbake::render::testing
