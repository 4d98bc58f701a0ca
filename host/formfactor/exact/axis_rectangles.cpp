// Maps two axis-aligned rectangles onto Ehlert and Smith's frames: parallel planes (z between them)
// or perpendicular planes (distances from the line where they meet, offsets along it).
#include "formfactor/exact/axis_rectangles.h"

#include <algorithm>
#include <utility>

namespace radbake::formfactor::exact {
namespace {

// The rectangle's extent along a coordinate axis other than its normal.
howell::Interval extent_along(const AxisRectangle& r, int axis) { return axis == (r.normal_axis + 1) % 3 ? r.u : r.v; }

// An extent measured from a plane toward the side that plane faces, clipped to that side: the
// distances from the common axis in the perpendicular formula, which must be ≥ 0.
howell::Interval in_front_of(howell::Interval extent, double plane_offset, int facing) {
  double lo = facing * (extent.lo - plane_offset), hi = facing * (extent.hi - plane_offset);
  if (lo > hi) std::swap(lo, hi);
  return {std::max(lo, 0.0), std::max(hi, 0.0)};
}

}  // namespace

std::array<glm::dvec3, 4> AxisRectangle::corners() const {
  const int iu = (normal_axis + 1) % 3, iv = (normal_axis + 2) % 3;
  auto point = [&](double pu, double pv) {
    glm::dvec3 p(0.0);
    p[normal_axis] = offset;
    p[iu] = pu;
    p[iv] = pv;
    return p;
  };
  // e_u × e_v = e_normal (cyclic axes), so this order is counter-clockwise seen from +normal.
  std::array<glm::dvec3, 4> c = {point(u.lo, v.lo), point(u.hi, v.lo), point(u.hi, v.hi), point(u.lo, v.hi)};
  if (facing < 0) std::swap(c[1], c[3]);
  return c;
}

double axis_rectangles_area_form_factor(const AxisRectangle& a, const AxisRectangle& b) {
  if (a.normal_axis == b.normal_axis) {
    if (a.facing == b.facing) return 0.0;  // coplanar, or one sees the other's back
    const double gap = a.facing * (b.offset - a.offset);
    if (gap <= 0.0) return 0.0;
    return a.area() * howell::parallel_rectangles(a.u, a.v, b.u, b.v, gap);
  }
  const int common = 3 - a.normal_axis - b.normal_axis;
  const howell::Interval x1 = in_front_of(extent_along(a, b.normal_axis), b.offset, b.facing);
  const howell::Interval z2 = in_front_of(extent_along(b, a.normal_axis), a.offset, a.facing);
  if (x1.length() <= 0.0 || z2.length() <= 0.0) return 0.0;
  const howell::Interval y1 = extent_along(a, common), y2 = extent_along(b, common);
  return x1.length() * y1.length() * howell::perpendicular_rectangles(x1, y1, z2, y2);
}

}  // namespace radbake::formfactor::exact
