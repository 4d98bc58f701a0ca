#include "lightmap/patch_interpolation.h"

#include <algorithm>
#include <cmath>

namespace radbake::lightmap {

namespace {

double cross(glm::dvec2 a, glm::dvec2 b) { return a.x * b.y - a.y * b.x; }

std::array<double, 4> barycentric(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c, glm::dvec2 p) {
  const double area = cross(b - a, c - a);
  const double wb = cross(p - a, c - a) / area;
  const double wc = cross(b - a, p - a) / area;
  return {1.0 - wb - wc, wb, wc, 0.0};
}

// Solves a + e·s + f·t + g·s·t = p for (s, t) (after Quilez, "inverse bilinear interpolation"):
// eliminating s leaves k2·t² + k1·t + k0 = 0; of its roots, the one in [0, 1] (or nearest).
glm::dvec2 inverse_bilinear(const std::array<glm::dvec2, 4>& q, glm::dvec2 p) {
  const glm::dvec2 e = q[1] - q[0], f = q[3] - q[0], g = q[0] - q[1] + q[2] - q[3], h = p - q[0];
  const double k2 = cross(g, f);
  const double k1 = cross(e, f) + cross(h, g);
  const double k0 = cross(h, e);
  double t = 0.0;
  // A parallelogram (g = 0) or a trapezoid with f ∥ g: the equation is linear.
  if (std::abs(k2) <= 1e-12 * std::max(std::abs(k1), 1e-300)) {
    t = -k0 / k1;
  } else {
    const double root = std::sqrt(std::max(k1 * k1 - 4.0 * k0 * k2, 0.0));
    // The numerically stable pair of roots (no cancellation between k1 and the root).
    const double qq = -0.5 * (k1 + std::copysign(root, k1));
    const double t1 = qq / k2, t2 = k0 / qq;
    const auto distance_outside = [](double x) { return std::max({0.0, -x, x - 1.0}); };
    t = distance_outside(t1) <= distance_outside(t2) ? t1 : t2;
  }
  // s from whichever coordinate of (e + g·t) is larger: no division by a near-zero.
  const glm::dvec2 along = e + g * t;
  const glm::dvec2 rest = h - f * t;
  const double s = std::abs(along.x) >= std::abs(along.y) ? rest.x / along.x : rest.y / along.y;
  return {s, t};
}

}  // namespace

bool contains(const PatchPolygon& polygon, glm::dvec2 point, double slack) {
  int positive = 0, negative = 0;
  for (int k = 0; k < polygon.count; ++k) {
    const glm::dvec2 a = polygon.corners[static_cast<std::size_t>(k)];
    const glm::dvec2 b = polygon.corners[static_cast<std::size_t>((k + 1) % polygon.count)];
    const double length = std::hypot(b.x - a.x, b.y - a.y);
    const double side = cross(b - a, point - a) / length;  // signed distance to the edge's line
    if (side > slack) ++positive;
    if (side < -slack) ++negative;
  }
  return positive == 0 || negative == 0;
}

std::array<double, 4> interpolation_weights(const PatchPolygon& polygon, glm::dvec2 point) {
  const auto& c = polygon.corners;
  if (polygon.count == 3) return barycentric(c[0], c[1], c[2], point);
  const glm::dvec2 st = inverse_bilinear(c, point);
  const double s = st.x, t = st.y;
  return {(1.0 - s) * (1.0 - t), s * (1.0 - t), s * t, (1.0 - s) * t};
}

}  // namespace radbake::lightmap
