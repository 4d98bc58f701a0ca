#include "lightmap/chart_frame.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace radbake::lightmap {

namespace {

// The first-guess basis: v is the world's up (+y) in the plane, so walls stand upright; a floor or
// ceiling, where up has no direction in the plane, takes −z (the far side of the room at the top).
void reference_basis(const glm::dvec3& n, glm::dvec3& u, glm::dvec3& v) {
  const glm::dvec3 up = std::abs(n.y) < 0.99 ? glm::dvec3(0.0, 1.0, 0.0) : glm::dvec3(0.0, 0.0, -1.0);
  v = glm::normalize(up - glm::dot(up, n) * n);
  u = glm::cross(v, n);  // so that n × u = v
}

}  // namespace

ChartFrame chart_frame(const scene::PatchMesh& mesh, const std::vector<int>& patches) {
  if (patches.empty()) throw std::invalid_argument("lightmap: a chart needs at least one patch");
  ChartFrame frame;
  glm::dvec3 summed(0.0);
  std::vector<int> vertices;
  for (int p : patches) {
    const scene::Patch& patch = mesh.patches[static_cast<std::size_t>(p)];
    summed += patch.area * patch.normal;
    for (int k = 0; k < patch.vertex_count; ++k) vertices.push_back(patch.vertices[static_cast<std::size_t>(k)]);
  }
  const double length = glm::length(summed);
  if (!(length > 0.0) || !std::isfinite(length))
    throw std::invalid_argument("lightmap: surface " +
                                std::to_string(mesh.patches[static_cast<std::size_t>(patches[0])].surface) +
                                " has no area to chart");
  frame.normal = summed / length;
  std::sort(vertices.begin(), vertices.end());
  vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());

  glm::dvec3 u0, v0;
  reference_basis(frame.normal, u0, v0);

  // Candidate turns: each patch edge's direction in (u0, v0), folded into [0, π/2) since a
  // rectangle turned by a quarter turn is the same rectangle.
  const double quarter = std::numbers::pi / 2.0;
  std::vector<double> turns{0.0};
  for (int p : patches) {
    const scene::Patch& patch = mesh.patches[static_cast<std::size_t>(p)];
    for (int k = 0; k < patch.vertex_count; ++k) {
      const glm::dvec3 edge =
          mesh.positions[static_cast<std::size_t>(patch.vertices[static_cast<std::size_t>((k + 1) % patch.vertex_count)])] -
          mesh.positions[static_cast<std::size_t>(patch.vertices[static_cast<std::size_t>(k)])];
      double turn = std::fmod(std::atan2(glm::dot(edge, v0), glm::dot(edge, u0)), quarter);
      if (turn < 0.0) turn += quarter;
      if (turn > quarter - 1e-9) turn = 0.0;
      turns.push_back(std::round(turn * 1e9) / 1e9);
    }
  }
  std::sort(turns.begin(), turns.end());
  turns.erase(std::unique(turns.begin(), turns.end()), turns.end());

  double best_area = std::numeric_limits<double>::infinity();
  for (double turn : turns) {
    const glm::dvec3 u = std::cos(turn) * u0 + std::sin(turn) * v0;
    const glm::dvec3 v = glm::cross(frame.normal, u);
    glm::dvec2 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
    for (int i : vertices) {
      const glm::dvec3& p = mesh.positions[static_cast<std::size_t>(i)];
      const glm::dvec2 q(glm::dot(p, u), glm::dot(p, v));
      lo = glm::min(lo, q);
      hi = glm::max(hi, q);
    }
    const double area = (hi.x - lo.x) * (hi.y - lo.y);
    // Strictly smaller by more than rounding: the smallest turn wins a tie.
    if (area < best_area * (1.0 - 1e-12)) {
      best_area = area;
      frame.u = u;
      frame.v = v;
      frame.min = lo;
      frame.max = hi;
    }
  }
  return frame;
}

}  // namespace radbake::lightmap
