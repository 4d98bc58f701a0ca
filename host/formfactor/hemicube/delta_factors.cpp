#include "formfactor/hemicube/delta_factors.h"

#include <array>
#include <cstddef>
#include <numbers>
#include <utility>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "formfactor/exact/point_to_polygon.h"
#include "formfactor/hemicube/hemicube_faces.h"

namespace radbake::formfactor::hemicube {
namespace {

// The exact factor from the cube's centre (normal +n, the local z axis) to the pixel
// [x0, x1] × [y0, y1] of `face` at depth 1.
double pixel_factor(Face face, double x0, double x1, double y0, double y1) {
  std::array<glm::dvec3, 4> corners = {from_face(face, {x0, y0, 1.0}), from_face(face, {x1, y0, 1.0}),
                                       from_face(face, {x1, y1, 1.0}), from_face(face, {x0, y1, 1.0})};
  // The kernel wants the polygon counter-clockwise seen from the side it faces, which must be the
  // centre's side: flip the order if its normal points away from the origin.
  const glm::dvec3 centre = 0.25 * (corners[0] + corners[1] + corners[2] + corners[3]);
  const glm::dvec3 normal = glm::cross(corners[1] - corners[0], corners[2] - corners[0]);
  if (glm::dot(normal, centre) > 0.0) std::swap(corners[1], corners[3]);
  return exact::point_to_polygon(glm::dvec3(0.0), glm::dvec3(0.0, 0.0, 1.0), corners);
}

}  // namespace

DeltaFactors make_delta_factors(int resolution) {
  DeltaFactors d;
  d.resolution = resolution;
  const int half = resolution / 2;
  const double h = 2.0 / resolution;
  d.top.resize(static_cast<std::size_t>(resolution) * resolution);
  d.side.resize(static_cast<std::size_t>(half) * resolution);
  auto top = [&](int row, int col) -> double& { return d.top[static_cast<std::size_t>(row) * resolution + col]; };
  auto side = [&](int row, int col) -> double& { return d.side[static_cast<std::size_t>(row) * resolution + col]; };
  // The factors are symmetric under x → −x and y → −y (and x ↔ y on the top face): compute one
  // octant of the top and one half of each side row, and copy the rest. A quarter of the work (at
  // 512 the full tables took 0.2 s) and exactly symmetric tables.
  for (int row = half; row < resolution; ++row)
    for (int col = row; col < resolution; ++col) {
      const double x0 = -1.0 + col * h, y0 = -1.0 + row * h;
      const double f = pixel_factor(Face::top, x0, x0 + h, y0, y0 + h);
      const int mr = resolution - 1 - row, mc = resolution - 1 - col;
      for (const auto& [r, c] : {std::pair{row, col}, {col, row}, {mr, col}, {col, mr}, {row, mc}, {mc, row}, {mr, mc}, {mc, mr}})
        top(r, c) = f;
    }
  for (int row = 0; row < half; ++row)
    for (int col = half; col < resolution; ++col) {
      const double x0 = -1.0 + col * h, y0 = row * h;
      side(row, col) = side(row, resolution - 1 - col) = pixel_factor(Face::plus_u, x0, x0 + h, y0, y0 + h);
    }
  double top_sum = 0.0, side_sum = 0.0;
  for (const double f : d.top) top_sum += f;
  for (const double f : d.side) side_sum += f;
  d.raw_sum = top_sum + 4.0 * side_sum;
  for (double& f : d.top) f /= d.raw_sum;
  for (double& f : d.side) f /= d.raw_sum;
  return d;
}

double midpoint_rule_sum(int resolution) {
  const double h = 2.0 / resolution, area = h * h;
  double sum = 0.0;
  for (int row = 0; row < resolution; ++row)
    for (int col = 0; col < resolution; ++col) {
      const double x = -1.0 + (col + 0.5) * h, y = -1.0 + (row + 0.5) * h;
      const double q = x * x + y * y + 1.0;
      sum += area / (std::numbers::pi * q * q);
    }
  // Side face pixels at height z (0 … 1) across x: z ΔA / (π (x² + z² + 1)²), four faces.
  for (int row = 0; row < resolution / 2; ++row)
    for (int col = 0; col < resolution; ++col) {
      const double x = -1.0 + (col + 0.5) * h, z = (row + 0.5) * h;
      const double q = x * x + z * z + 1.0;
      sum += 4.0 * z * area / (std::numbers::pi * q * q);
    }
  return sum;
}

}  // namespace radbake::formfactor::hemicube
