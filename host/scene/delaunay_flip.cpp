#include "scene/delaunay_flip.h"

#include <cstddef>
#include <map>
#include <utility>

#include <glm/glm.hpp>

namespace radbake::scene {

namespace {

double orient(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

// > 0 when d lies inside the circumcircle of counter-clockwise a, b, c; unitless (over L⁴).
double in_circle(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c, const glm::dvec2& d) {
  const glm::dvec2 p = a - d, q = b - d, r = c - d;
  const double pp = glm::dot(p, p), qq = glm::dot(q, q), rr = glm::dot(r, r);
  const double det = pp * (q.x * r.y - q.y * r.x) - qq * (p.x * r.y - p.y * r.x) + rr * (p.x * q.y - p.y * q.x);
  const double scale = pp * qq + qq * rr + rr * pp;
  return scale > 0.0 ? det / scale : 0.0;
}

}  // namespace

std::vector<std::array<int, 3>> flip_to_delaunay(const std::vector<glm::dvec2>& points, std::vector<std::array<int, 3>> triangles,
                                                 const std::function<bool(int, int)>& fixed) {
  const auto at = [&](int v) { return points[static_cast<std::size_t>(v)]; };
  // Directed edge a → b → the triangle holding it.
  std::map<std::pair<int, int>, std::size_t> owner;
  const auto own = [&](std::size_t t) {
    for (std::size_t k = 0; k < 3; ++k) owner[{triangles[t][k], triangles[t][(k + 1) % 3]}] = t;
  };
  for (std::size_t t = 0; t < triangles.size(); ++t) own(t);
  for (int pass = 0; pass < 64; ++pass) {
    bool flipped = false;
    for (std::size_t i = 0; i < triangles.size(); ++i)
      for (std::size_t e = 0; e < 3; ++e) {
        const int a = triangles[i][e], b = triangles[i][(e + 1) % 3], c = triangles[i][(e + 2) % 3];
        const auto across = owner.find({b, a});
        if (across == owner.end() || (fixed && fixed(a, b))) continue;
        const std::size_t j = across->second;
        int d = -1;
        for (std::size_t k = 0; k < 3; ++k)
          if (triangles[j][k] != a && triangles[j][k] != b) d = triangles[j][k];
        // The quad a, d, b, c must be strictly convex for c–d to replace a–b.
        const double tol = 1e-12 * (glm::dot(at(a) - at(b), at(a) - at(b)) + glm::dot(at(c) - at(d), at(c) - at(d)));
        if (orient(at(c), at(a), at(d)) <= tol || orient(at(d), at(b), at(c)) <= tol) continue;
        if (in_circle(at(a), at(b), at(c), at(d)) <= 1e-9) continue;
        owner.erase({a, b});
        owner.erase({b, a});
        triangles[i] = {c, a, d};
        triangles[j] = {d, b, c};
        own(i);
        own(j);
        flipped = true;
      }
    if (!flipped) break;
  }
  return triangles;
}

}  // namespace radbake::scene
