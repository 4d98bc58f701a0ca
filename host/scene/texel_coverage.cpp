#include "scene/texel_coverage.h"

#include <limits>
#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

#include "scene/polygon.h"

namespace radbake::scene {

std::vector<glm::dvec2> clip_axis(const std::vector<glm::dvec2>& polygon, int axis, double bound, bool keep_above) {
  std::vector<glm::dvec2> out;
  const auto inside = [&](const glm::dvec2& p) { return keep_above ? p[axis] >= bound : p[axis] <= bound; };
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const glm::dvec2& a = polygon[i];
    const glm::dvec2& b = polygon[(i + 1) % polygon.size()];
    if (inside(a)) out.push_back(a);
    if (inside(a) != inside(b)) {
      const double t = (bound - a[axis]) / (b[axis] - a[axis]);
      glm::dvec2 p = a + t * (b - a);
      p[axis] = bound;  // exactly on the line: neighbouring cells share the cut
      out.push_back(p);
    }
  }
  return out;
}

TexelIntegral integrate_texels(const Texture& texture, const std::vector<glm::dvec2>& uv) {
  TexelIntegral r;
  if (uv.size() < 3 || texture.width <= 0 || texture.height <= 0) return r;
  // Texel space: one unit a texel.
  std::vector<glm::dvec2> p;
  glm::dvec2 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
  for (const glm::dvec2& q : uv) {
    p.emplace_back(q.x * texture.width, q.y * texture.height);
    lo = glm::min(lo, p.back());
    hi = glm::max(hi, p.back());
  }
  // Texel indices must stay integers a double holds exactly (the scene keeps |uv| ≤ 10^6).
  if (!(glm::all(glm::lessThan(glm::abs(lo), glm::dvec2(0x1p52))) && glm::all(glm::lessThan(glm::abs(hi), glm::dvec2(0x1p52)))))
    return r;
  const double texel_area = 1.0 / (static_cast<double>(texture.width) * texture.height);
  r.area = std::abs(signed_area(p)) * texel_area;
  if (!(r.area > 0.0)) return r;
  const double x0 = std::floor(lo.x), y0 = std::floor(lo.y);
  const double cells = (std::ceil(hi.x) - x0) * (std::ceil(hi.y) - y0);
  const double k = cells > kCoverageCellBudget ? std::ceil(std::sqrt(cells / kCoverageCellBudget)) : 1.0;
  const long long rows = static_cast<long long>(std::ceil((hi.y - y0) / k));
  const long long columns = static_cast<long long>(std::ceil((hi.x - x0) / k));
  for (long long j = 0; j < rows; ++j) {
    const double ya = y0 + static_cast<double>(j) * k;
    const std::vector<glm::dvec2> row = clip_axis(clip_axis(p, 1, ya, true), 1, ya + k, false);
    if (row.size() < 3) continue;
    double row_lo = std::numeric_limits<double>::infinity(), row_hi = -std::numeric_limits<double>::infinity();
    for (const glm::dvec2& q : row) {
      row_lo = std::min(row_lo, q.x);
      row_hi = std::max(row_hi, q.x);
    }
    const long long first = std::max(0LL, static_cast<long long>(std::floor((row_lo - x0) / k)));
    const long long last = std::min(columns - 1, static_cast<long long>(std::floor((row_hi - x0) / k)));
    // Cells wholly inside need no clip: the polygon's left edge x(y) is convex and its right edge
    // concave, so over the strip the section [left, right] is narrowest at the strip's top or
    // bottom line, where the clip left vertices exactly on the line.
    double top_lo = std::numeric_limits<double>::infinity(), top_hi = -std::numeric_limits<double>::infinity(),
           bottom_lo = std::numeric_limits<double>::infinity(), bottom_hi = -std::numeric_limits<double>::infinity();
    for (const glm::dvec2& q : row) {
      if (q.y == ya) top_lo = std::min(top_lo, q.x), top_hi = std::max(top_hi, q.x);
      if (q.y == ya + k) bottom_lo = std::min(bottom_lo, q.x), bottom_hi = std::max(bottom_hi, q.x);
    }
    const double inner_lo = std::max(top_lo, bottom_lo), inner_hi = std::min(top_hi, bottom_hi);
    for (long long i = first; i <= last; ++i) {
      const double xa = x0 + static_cast<double>(i) * k;
      double area = k * k;
      if (!(xa >= inner_lo && xa + k <= inner_hi)) {
        const std::vector<glm::dvec2> cell = clip_axis(clip_axis(row, 0, xa, true), 0, xa + k, false);
        if (cell.size() < 3) continue;
        area = std::abs(signed_area(cell));
      }
      // The texel under the cell's centre: the cell itself when k = 1.
      const auto tx = static_cast<long long>(std::floor(xa + 0.5 * k)), ty = static_cast<long long>(std::floor(ya + 0.5 * k));
      r.sum += texture.texel(tx, ty) * (area * texel_area);
    }
  }
  return r;
}

}  // namespace radbake::scene
