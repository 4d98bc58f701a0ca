#include "scene/polygon.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <glm/glm.hpp>

namespace radbake::scene {

namespace {

double cross2(const glm::dvec2& a, const glm::dvec2& b) { return a.x * b.y - a.y * b.x; }

double orientation(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) { return cross2(b - a, c - a); }

// Closed segments ab and cd share a point.
bool segments_touch(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c, const glm::dvec2& d) {
  const double scale = std::max({glm::length(b - a), glm::length(d - c), 1e-300});
  const double eps = 1e-12 * scale * scale;
  const double o1 = orientation(a, b, c), o2 = orientation(a, b, d);
  const double o3 = orientation(c, d, a), o4 = orientation(c, d, b);
  auto on_segment = [](const glm::dvec2& p, const glm::dvec2& q, const glm::dvec2& r) {
    return std::min(p.x, q.x) <= r.x && r.x <= std::max(p.x, q.x) && std::min(p.y, q.y) <= r.y && r.y <= std::max(p.y, q.y);
  };
  if (((o1 > eps && o2 < -eps) || (o1 < -eps && o2 > eps)) && ((o3 > eps && o4 < -eps) || (o3 < -eps && o4 > eps))) {
    return true;
  }
  return (std::abs(o1) <= eps && on_segment(a, b, c)) || (std::abs(o2) <= eps && on_segment(a, b, d)) ||
         (std::abs(o3) <= eps && on_segment(c, d, a)) || (std::abs(o4) <= eps && on_segment(c, d, b));
}

// p inside or on the boundary of counter-clockwise triangle abc.
bool in_triangle(const glm::dvec2& p, const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c, double eps) {
  return orientation(a, b, p) >= -eps && orientation(b, c, p) >= -eps && orientation(c, a, p) >= -eps;
}

}  // namespace

glm::dvec3 newell_normal(const std::vector<glm::dvec3>& points) {
  // Relative to the first vertex, so large coordinates do not cost precision.
  glm::dvec3 n(0.0);
  const glm::dvec3 o = points.empty() ? glm::dvec3(0.0) : points[0];
  for (std::size_t i = 0; i < points.size(); ++i) {
    n += glm::cross(points[i] - o, points[(i + 1) % points.size()] - o);
  }
  return n;
}

double polygon_area(const std::vector<glm::dvec3>& points) { return 0.5 * glm::length(newell_normal(points)); }

glm::dvec3 polygon_centroid(const std::vector<glm::dvec3>& points) {
  const glm::dvec3 n = newell_normal(points);
  const double n2 = glm::dot(n, n);
  if (n2 == 0.0) {
    glm::dvec3 mean(0.0);
    for (const auto& p : points) mean += p;
    return mean / static_cast<double>(points.size());
  }
  glm::dvec3 weighted(0.0);
  double total = 0.0;
  for (std::size_t i = 1; i + 1 < points.size(); ++i) {
    const double w = glm::dot(glm::cross(points[i] - points[0], points[i + 1] - points[0]), n);
    weighted += w * (points[0] + points[i] + points[i + 1]) / 3.0;
    total += w;
  }
  return weighted / total;
}

double plane_deviation(const std::vector<glm::dvec3>& points, const glm::dvec3& unit_normal) {
  glm::dvec3 mean(0.0);
  for (const auto& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  double worst = 0.0;
  for (const auto& p : points) worst = std::max(worst, std::abs(glm::dot(p - mean, unit_normal)));
  return worst;
}

PlaneFrame PlaneFrame::from(const glm::dvec3& origin, const glm::dvec3& unit_normal) {
  // The axis least aligned with n gives a well-conditioned u.
  const glm::dvec3 a = glm::abs(unit_normal);
  const glm::dvec3 axis = (a.x <= a.y && a.x <= a.z) ? glm::dvec3(1, 0, 0)
                          : (a.y <= a.z)             ? glm::dvec3(0, 1, 0)
                                                     : glm::dvec3(0, 0, 1);
  PlaneFrame f;
  f.origin = origin;
  f.n = unit_normal;
  f.u = glm::normalize(glm::cross(unit_normal, axis));
  f.v = glm::cross(unit_normal, f.u);
  return f;
}

glm::dvec2 PlaneFrame::project(const glm::dvec3& p) const {
  const glm::dvec3 d = p - origin;
  return {glm::dot(d, u), glm::dot(d, v)};
}

std::vector<glm::dvec2> PlaneFrame::project(const std::vector<glm::dvec3>& points) const {
  std::vector<glm::dvec2> out;
  out.reserve(points.size());
  for (const auto& p : points) out.push_back(project(p));
  return out;
}

double signed_area(const std::vector<glm::dvec2>& polygon) {
  double twice = 0.0;
  for (std::size_t i = 0; i < polygon.size(); ++i) twice += cross2(polygon[i], polygon[(i + 1) % polygon.size()]);
  return 0.5 * twice;
}

bool is_simple(const std::vector<glm::dvec2>& polygon) {
  const std::size_t n = polygon.size();
  if (n < 3) return false;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      if (polygon[i] == polygon[j]) return false;
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const bool adjacent = j == i + 1 || (i == 0 && j == n - 1);
      if (adjacent) continue;
      if (segments_touch(polygon[i], polygon[(i + 1) % n], polygon[j], polygon[(j + 1) % n])) return false;
    }
  }
  return true;
}

bool is_strictly_convex(const std::vector<glm::dvec2>& polygon, double tolerance) {
  const std::size_t n = polygon.size();
  if (n < 3) return false;
  for (std::size_t i = 0; i < n; ++i) {
    const glm::dvec2 e0 = polygon[(i + 1) % n] - polygon[i];
    const glm::dvec2 e1 = polygon[(i + 2) % n] - polygon[(i + 1) % n];
    if (cross2(e0, e1) <= tolerance * glm::length(e0) * glm::length(e1)) return false;
  }
  return true;
}

std::vector<std::array<int, 3>> triangulate(const std::vector<glm::dvec2>& polygon) {
  std::vector<std::array<int, 3>> triangles;
  std::vector<int> remaining(polygon.size());
  std::iota(remaining.begin(), remaining.end(), 0);
  double scale = 0.0;
  for (const auto& p : polygon) scale = std::max({scale, std::abs(p.x - polygon[0].x), std::abs(p.y - polygon[0].y)});
  const double eps = 1e-12 * scale * scale;
  while (remaining.size() > 3) {
    const std::size_t m = remaining.size();
    bool clipped = false;
    for (std::size_t k = 0; k < m && !clipped; ++k) {
      const int ip = remaining[(k + m - 1) % m], ic = remaining[k], in = remaining[(k + 1) % m];
      const glm::dvec2 &a = polygon[static_cast<std::size_t>(ip)], &b = polygon[static_cast<std::size_t>(ic)],
                       &c = polygon[static_cast<std::size_t>(in)];
      if (orientation(a, b, c) <= eps) continue;  // reflex or collinear: not an ear
      bool blocked = false;
      for (int other : remaining) {
        if (other == ip || other == ic || other == in) continue;
        if (in_triangle(polygon[static_cast<std::size_t>(other)], a, b, c, eps)) {
          blocked = true;
          break;
        }
      }
      if (blocked) continue;
      triangles.push_back({ip, ic, in});
      remaining.erase(remaining.begin() + static_cast<std::ptrdiff_t>(k));
      clipped = true;
    }
    if (!clipped) return {};
  }
  if (orientation(polygon[static_cast<std::size_t>(remaining[0])], polygon[static_cast<std::size_t>(remaining[1])],
                  polygon[static_cast<std::size_t>(remaining[2])]) <= eps) {
    return {};  // the last three are collinear: a vertex would be left on an edge
  }
  triangles.push_back({remaining[0], remaining[1], remaining[2]});
  return triangles;
}

double triangle_overlap_area(const std::array<glm::dvec2, 3>& a, const std::array<glm::dvec2, 3>& b) {
  std::vector<glm::dvec2> subject(a.begin(), a.end());
  for (int e = 0; e < 3 && !subject.empty(); ++e) {
    const glm::dvec2 p = b[static_cast<std::size_t>(e)], q = b[static_cast<std::size_t>((e + 1) % 3)];
    std::vector<glm::dvec2> kept;
    for (std::size_t i = 0; i < subject.size(); ++i) {
      const glm::dvec2 s = subject[i], t = subject[(i + 1) % subject.size()];
      const double ds = orientation(p, q, s), dt = orientation(p, q, t);
      if (ds >= 0) kept.push_back(s);
      if ((ds >= 0) != (dt >= 0)) kept.push_back(s + (t - s) * (ds / (ds - dt)));
    }
    subject = std::move(kept);
  }
  return subject.size() < 3 ? 0.0 : std::max(0.0, signed_area(subject));
}

std::optional<double> point_inside_segment(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b, double tolerance) {
  const glm::dvec3 ab = b - a;
  const double len2 = glm::dot(ab, ab);
  if (len2 == 0.0) return std::nullopt;
  const double t = glm::dot(p - a, ab) / len2;
  const double len = std::sqrt(len2);
  if (t * len <= tolerance || (1.0 - t) * len <= tolerance) return std::nullopt;  // at or beyond an end
  if (glm::length(a + t * ab - p) > tolerance) return std::nullopt;
  return t;
}

}  // namespace radbake::scene
