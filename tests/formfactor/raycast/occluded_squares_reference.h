// The exact factor between parallel unit squares (patch 0 at z = 0 facing up, patch 1 at z = gap
// facing down) with an axis-aligned square occluder between them, which no closed form covers:
//
//     F_01 = ∫_{patch 0} [ F(dA_p → patch 1) − F(dA_p → patch 1 ∩ shadow(p)) ] dA_p,
//
// the shadow of the occluder cast from p onto the plane z = gap being a square again, so its
// intersection with patch 1 is a rectangle and both terms are exact point-to-polygon factors. The
// integrand is smooth except where a shadow edge crosses an edge of patch 1; the integral is split
// at those p and each piece done by Gauss–Legendre (order 24 per axis: converged to ~1e-12).
#pragma once

#include <algorithm>
#include <vector>

#include "ff_test_scenes.h"
#include "formfactor/exact/gauss_legendre.h"
#include "formfactor/exact/point_to_polygon.h"

namespace radbake::formfactor::testing {

struct SquareOccluder {
  double x = 0.25, y = 0.25, side = 0.5, height = 0.5;  // lower corner, side, plane z = height
};

// The p-coordinates in (0, 1) where a shadow edge of the occluder's interval [lo, lo + side] meets
// 0 or 1 on the receiver: p + (e − p)·m = bound with m = gap/height.
inline std::vector<double> breaks(double lo, double side, double m) {
  std::vector<double> b = {0.0, 1.0};
  for (double e : {lo, lo + side})
    for (double bound : {0.0, 1.0}) {
      const double p = (bound - e * m) / (1.0 - m);
      if (p > 0.0 && p < 1.0) b.push_back(p);
    }
  std::sort(b.begin(), b.end());
  return b;
}

inline double occluded_squares_factor(double gap, const SquareOccluder& o) {
  const double m = gap / o.height;
  const auto rule = exact::gauss_legendre(24);
  const Polygon receiver = parallelogram({0, 0, gap}, {0, 1, 0}, {1, 0, 0});
  auto integrand = [&](double px, double py) {
    const glm::dvec3 p{px, py, 0.0}, up{0, 0, 1};
    double f = exact::point_to_polygon(p, up, receiver);
    const double x0 = std::max(0.0, px + (o.x - px) * m), x1 = std::min(1.0, px + (o.x + o.side - px) * m);
    const double y0 = std::max(0.0, py + (o.y - py) * m), y1 = std::min(1.0, py + (o.y + o.side - py) * m);
    if (x1 > x0 && y1 > y0) f -= exact::point_to_polygon(p, up, parallelogram({x0, y0, gap}, {0, y1 - y0, 0}, {x1 - x0, 0, 0}));
    return f;
  };
  const std::vector<double> bx = breaks(o.x, o.side, m), by = breaks(o.y, o.side, m);
  double sum = 0.0;
  for (std::size_t a = 0; a + 1 < bx.size(); ++a)
    for (std::size_t b = 0; b + 1 < by.size(); ++b) {
      const double hx = 0.5 * (bx[a + 1] - bx[a]), cx = 0.5 * (bx[a + 1] + bx[a]);
      const double hy = 0.5 * (by[b + 1] - by[b]), cy = 0.5 * (by[b + 1] + by[b]);
      for (std::size_t u = 0; u < rule.node.size(); ++u)
        for (std::size_t v = 0; v < rule.node.size(); ++v)
          sum += rule.weight[u] * rule.weight[v] * hx * hy * integrand(cx + hx * rule.node[u], cy + hy * rule.node[v]);
    }
  return sum;
}

}  // namespace radbake::formfactor::testing
