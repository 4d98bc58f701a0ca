// Polygons for the form-factor tests, built so that their orientation (counter-clockwise seen from
// the side they face) is explicit at every call.
#pragma once

#include <cmath>
#include <cstddef>
#include <numbers>
#include <random>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

namespace radbake::formfactor::exact::testing {

using Polygon = std::vector<glm::dvec3>;

// origin, origin + u, origin + u + v, origin + v: faces u × v.
inline Polygon parallelogram(const glm::dvec3& origin, const glm::dvec3& u, const glm::dvec3& v) {
  return {origin, origin + u, origin + u + v, origin + v};
}

// A regular n-gon of circumradius r around `centre`, in the plane spanned by unit vectors u and v,
// facing u × v.
inline Polygon regular_polygon(const glm::dvec3& centre, const glm::dvec3& u, const glm::dvec3& v, double r, int n) {
  Polygon p;
  for (int k = 0; k < n; ++k) {
    const double angle = 2.0 * std::numbers::pi * k / n;
    p.push_back(centre + r * (std::cos(angle) * u + std::sin(angle) * v));
  }
  return p;
}

// The circumradius of the regular n-gon with the area of the disk of radius r, so that the polygons
// converge to the disk faster (the area deficit of the inscribed polygon is gone).
inline double equal_area_circumradius(double r, int n) {
  return r * std::sqrt(2.0 * std::numbers::pi / (n * std::sin(2.0 * std::numbers::pi / n)));
}

// Triangles fanned from vertex 0: same area, same orientation, edges at other angles.
inline std::vector<Polygon> fan_triangles(const Polygon& p) {
  std::vector<Polygon> t;
  for (std::size_t k = 1; k + 1 < p.size(); ++k) t.push_back({p[0], p[k], p[k + 1]});
  return t;
}

// The polygon moved rigidly: x → rotation · x + shift.
inline Polygon moved(const Polygon& p, const glm::dmat3& rotation, const glm::dvec3& shift) {
  Polygon out;
  for (const glm::dvec3& x : p) out.push_back(rotation * x + shift);
  return out;
}

// A rotation about a unit axis (Rodrigues).
inline glm::dmat3 rotation(const glm::dvec3& axis_in, double angle) {
  const glm::dvec3 a = glm::normalize(axis_in);
  const double c = std::cos(angle), s = std::sin(angle);
  glm::dmat3 m(c);
  for (int col = 0; col < 3; ++col)
    for (int row = 0; row < 3; ++row) m[col][row] += (1.0 - c) * a[row] * a[col];
  const glm::dmat3 cross(0.0, a.z, -a.y,   // column 0
                         -a.z, 0.0, a.x,   // column 1
                         a.y, -a.x, 0.0);  // column 2
  return m + s * cross;
}

// A random rotation from three uniform angles (good enough to avoid special alignments).
inline glm::dmat3 random_rotation(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> angle(0.0, 2.0 * std::numbers::pi), unit(-1.0, 1.0);
  // Braces: the three draws happen left to right on every compiler.
  const glm::dvec3 axis{unit(rng), unit(rng), unit(rng) + 0.1};
  const double turn = angle(rng);
  return rotation(axis, turn);
}

}  // namespace radbake::formfactor::exact::testing
