#include "render/camera_placement.h"

#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <string>

#include <glm/geometric.hpp>

namespace radbake::render {

namespace {

constexpr int kDirections = 64;

// The point of triangle abc nearest p (Ericson, Real-Time Collision Detection §5.1.5).
glm::dvec3 closest_point(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  const glm::dvec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const glm::dvec3 bp = p - b;
  const double d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));
  const glm::dvec3 cp = p - c;
  const double d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const double denominator = 1.0 / (va + vb + vc);
  return a + ab * (vb * denominator) + ac * (vc * denominator);
}

// The distance along the ray to triangle abc (Möller–Trumbore, edges included), if it is hit ahead.
std::optional<double> ray_hit(const glm::dvec3& origin, const glm::dvec3& dir, const glm::dvec3& a, const glm::dvec3& b,
                              const glm::dvec3& c) {
  const glm::dvec3 e1 = b - a, e2 = c - a;
  const glm::dvec3 pv = glm::cross(dir, e2);
  const double det = glm::dot(e1, pv);
  if (std::abs(det) < 1e-300) return std::nullopt;
  const glm::dvec3 tv = origin - a;
  const double u = glm::dot(tv, pv) / det;
  if (u < 0.0 || u > 1.0) return std::nullopt;
  const glm::dvec3 qv = glm::cross(tv, e1);
  const double v = glm::dot(dir, qv) / det;
  if (v < 0.0 || u + v > 1.0) return std::nullopt;
  const double t = glm::dot(e2, qv) / det;
  return t > 0.0 ? std::optional<double>(t) : std::nullopt;
}

std::string point(const glm::dvec3& p) {
  char text[96];
  std::snprintf(text, sizeof text, "(%g, %g, %g)", p.x, p.y, p.z);
  return text;
}

}  // namespace

void check_camera_placement(const scene::Scene& scene, const scene::PatchMesh& mesh, const std::vector<ViewTriangle>& triangles,
                            const ViewCamera& camera) {
  auto at = [&mesh](int v) -> const glm::dvec3& { return mesh.positions[static_cast<std::size_t>(v)]; };
  auto name = [&scene](const ViewTriangle& t) { return scene.surfaces[static_cast<std::size_t>(t.surface)].name; };
  const glm::dvec3& eye = camera.eye;

  const double on_surface = 1e-3 * view_extent(mesh);
  for (const ViewTriangle& t : triangles) {
    if (glm::length(closest_point(eye, at(t.vertices[0]), at(t.vertices[1]), at(t.vertices[2])) - eye) < on_surface)
      throw std::invalid_argument("camera: the eye " + point(eye) + " is in surface '" + name(t) + "' (closer than " +
                                  std::to_string(on_surface) + " scene units); move it off the surface (--camera)");
  }

  int hits = 0, back_hits = 0;
  const ViewTriangle* first_back = nullptr;
  const double golden_angle = std::acos(-1.0) * (3.0 - std::sqrt(5.0));
  for (int k = 0; k < kDirections; ++k) {
    const double z = 1.0 - (2.0 * k + 1.0) / kDirections;
    const double r = std::sqrt(1.0 - z * z);
    const glm::dvec3 dir{r * std::cos(golden_angle * k), r * std::sin(golden_angle * k), z};
    const ViewTriangle* nearest = nullptr;
    double nearest_t = 0.0;
    for (const ViewTriangle& t : triangles) {
      const auto hit = ray_hit(eye, dir, at(t.vertices[0]), at(t.vertices[1]), at(t.vertices[2]));
      if (hit && (!nearest || *hit < nearest_t)) nearest = &t, nearest_t = *hit;
    }
    if (!nearest) continue;
    ++hits;
    if (glm::dot(dir, nearest->normal) > 0.0) {
      ++back_hits;
      if (!first_back) first_back = nearest;
    }
  }
  if (4 * hits >= 3 * kDirections && 2 * back_hits > hits)
    throw std::invalid_argument("camera: the eye " + point(eye) + " is inside a solid: " + std::to_string(back_hits) + " of " +
                                std::to_string(kDirections) + " directions from it meet the back of a surface first (such as '" +
                                name(*first_back) + "'); move it out (--camera)");
}

}  // namespace radbake::render
