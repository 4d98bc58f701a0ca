#include "scene/patch_albedo.h"

#include <limits>
#include <algorithm>
#include <array>
#include <cmath>

#include <glm/glm.hpp>

#include "scene/polygon.h"
#include "scene/texel_coverage.h"

namespace radbake::scene {

namespace {

// Keeps the part of a convex polygon left of the directed line a → b (Sutherland–Hodgman).
std::vector<glm::dvec2> clip_left_of(const std::vector<glm::dvec2>& polygon, const glm::dvec2& a, const glm::dvec2& b) {
  const glm::dvec2 d = b - a;
  const auto side = [&](const glm::dvec2& p) { return d.x * (p.y - a.y) - d.y * (p.x - a.x); };
  std::vector<glm::dvec2> out;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const glm::dvec2& p = polygon[i];
    const glm::dvec2& q = polygon[(i + 1) % polygon.size()];
    const double sp = side(p), sq = side(q);
    if (sp >= 0.0) out.push_back(p);
    if ((sp >= 0.0) != (sq >= 0.0)) out.push_back(p + (sp / (sp - sq)) * (q - p));
  }
  return out;
}

}  // namespace

glm::dvec3 patch_albedo(const Texture& texture, const std::vector<TextureTriangle>& triangles,
                        const std::vector<glm::dvec3>& points, const glm::dvec3& normal) {
  const PlaneFrame frame = PlaneFrame::from(points[0], normal);
  const std::vector<glm::dvec2> patch = frame.project(points);
  const double patch_area = std::abs(signed_area(patch));
  if (!(patch_area > 0.0)) return glm::dvec3(1.0);
  glm::dvec2 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
  for (const glm::dvec2& q : patch) {
    lo = glm::min(lo, q);
    hi = glm::max(hi, q);
  }

  glm::dvec3 sum(0.0);
  double covered = 0.0;
  for (const TextureTriangle& t : triangles) {
    std::array<glm::dvec2, 3> c{frame.project(t.position[0]), frame.project(t.position[1]), frame.project(t.position[2])};
    const glm::dvec2 tlo = glm::min(glm::min(c[0], c[1]), c[2]), thi = glm::max(glm::max(c[0], c[1]), c[2]);
    if (tlo.x > hi.x || tlo.y > hi.y || thi.x < lo.x || thi.y < lo.y) continue;
    const double twice = (c[1].x - c[0].x) * (c[2].y - c[0].y) - (c[2].x - c[0].x) * (c[1].y - c[0].y);
    if (!(std::abs(twice) > 0.0)) continue;  // edge-on to the patch's plane: it covers nothing here
    std::array<glm::dvec2, 3> uv = t.uv;
    if (twice < 0.0) {  // counter-clockwise for the clip
      std::swap(c[1], c[2]);
      std::swap(uv[1], uv[2]);
    }
    std::vector<glm::dvec2> piece = patch;
    for (int e = 0; e < 3 && piece.size() >= 3; ++e) piece = clip_left_of(piece, c[e], c[(e + 1) % 3]);
    if (piece.size() < 3) continue;
    const double area = std::abs(signed_area(piece));
    if (!(area > 0.0)) continue;
    // The triangle's affine map into texture space, by barycentric coordinates.
    const double det = std::abs(twice);
    std::vector<glm::dvec2> piece_uv;
    glm::dvec2 centre(0.0);
    for (const glm::dvec2& q : piece) {
      const double b1 = ((q.x - c[0].x) * (c[2].y - c[0].y) - (c[2].x - c[0].x) * (q.y - c[0].y)) / det;
      const double b2 = ((c[1].x - c[0].x) * (q.y - c[0].y) - (q.x - c[0].x) * (c[1].y - c[0].y)) / det;
      piece_uv.push_back((1.0 - b1 - b2) * uv[0] + b1 * uv[1] + b2 * uv[2]);
      centre += piece_uv.back();
    }
    const TexelIntegral integral = integrate_texels(texture, piece_uv);
    if (integral.area > 0.0) {
      sum += integral.sum * (area / integral.area);
    } else {
      centre /= static_cast<double>(piece_uv.size());
      sum += texture.texel(static_cast<long long>(std::floor(centre.x * texture.width)),
                           static_cast<long long>(std::floor(centre.y * texture.height))) *
             area;
    }
    covered += area;
  }
  const double total = std::max(patch_area, covered);
  return (sum + glm::dvec3(total - covered)) / total;
}

}  // namespace radbake::scene
