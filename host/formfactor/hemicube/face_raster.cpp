#include "formfactor/hemicube/face_raster.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>

#include <glm/geometric.hpp>

namespace radbake::formfactor::hemicube {
namespace {

// Pixel centres sit at origin + (k + ½)·pixel. A polygon covers the centres in [lo, hi): half-open,
// so that of two polygons sharing an edge exactly one covers a centre lying on it (no gaps, no
// double cover, and no dependence on the drawing order there). Both bounds go through the same
// s = (t − origin)/pixel − ½, so the neighbour's first index is this one's last plus one exactly.
// Clamping in double first keeps far-away projected vertices (a polygon just past the near plane
// projects to ±1e7) from overflowing the int conversion.
double centre_index(double t, double origin, double pixel, int count) {
  return std::clamp(std::ceil((t - origin) / pixel - 0.5), 0.0, static_cast<double>(count));
}

int first_centre_at_or_after(double lo, double origin, double pixel, int count) {
  return static_cast<int>(centre_index(lo, origin, pixel, count));
}

int last_centre_before(double hi, double origin, double pixel, int count) {
  return static_cast<int>(centre_index(hi, origin, pixel, count)) - 1;
}

}  // namespace

FaceBuffer::FaceBuffer(int width, int height, double y_min)
    : width_(width),
      height_(height),
      y_min_(y_min),
      pixel_(2.0 / width),
      depth_(static_cast<std::size_t>(width) * height),
      items_(static_cast<std::size_t>(width) * height) {
  clear();
}

void FaceBuffer::clear() {
  std::fill(depth_.begin(), depth_.end(), std::numeric_limits<double>::infinity());
  std::fill(items_.begin(), items_.end(), kNoPatch);
}

void FaceBuffer::draw(std::span<const glm::dvec3> polygon, const glm::dvec3& normal, double offset, std::int32_t id) {
  if (polygon.size() < 3) return;
  projected_.clear();
  double y_lo = std::numeric_limits<double>::infinity(), y_hi = -y_lo;
  for (const glm::dvec3& p : polygon) {
    projected_.emplace_back(p.x / p.z, p.y / p.z);
    y_lo = std::min(y_lo, projected_.back().y);
    y_hi = std::max(y_hi, projected_.back().y);
  }
  const int row_first = first_centre_at_or_after(y_lo, y_min_, pixel_, height_);
  const int row_last = last_centre_before(y_hi, y_min_, pixel_, height_);
  const std::size_t n = projected_.size();
  for (int row = row_first; row <= row_last; ++row) {
    const double y = y_min_ + (row + 0.5) * pixel_;
    // The polygon is convex, so the row's centre line meets it in one interval: the extreme
    // crossings of the edges that span y.
    double x_lo = std::numeric_limits<double>::infinity(), x_hi = -x_lo;
    for (std::size_t k = 0; k < n; ++k) {
      glm::dvec2 a = projected_[k], b = projected_[(k + 1) % n];
      // The same edge in both polygons that share it, so the same crossing to the last bit: the
      // half-open rule then leaves no gap between them.
      if (b.y < a.y || (b.y == a.y && b.x < a.x)) std::swap(a, b);
      if (y < a.y || y > b.y) continue;
      const double x = a.y == b.y ? a.x : a.x + (y - a.y) * (b.x - a.x) / (b.y - a.y);
      const double x_end = a.y == b.y ? b.x : x;  // a horizontal edge on the row: all of it
      x_lo = std::min(x_lo, x);
      x_hi = std::max(x_hi, x_end);
    }
    if (!(x_lo <= x_hi)) continue;
    const int col_first = first_centre_at_or_after(x_lo, -1.0, pixel_, width_);
    const int col_last = last_centre_before(x_hi, -1.0, pixel_, width_);
    // Depth along the pixel's ray r = (x, y, 1): the point t·r on the plane has t = offset/(normal·r),
    // exact for planar polygons (no interpolation of 1/z), and affine in x for the denominator.
    const double base = normal.y * y + normal.z;
    const std::size_t row_start = static_cast<std::size_t>(row) * width_;
    for (int col = col_first; col <= col_last; ++col) {
      const double x = -1.0 + (col + 0.5) * pixel_;
      const double depth = offset / (normal.x * x + base);
      // Rounding at a silhouette can give a ray grazing the plane: not a visible point.
      if (!(depth > 0.0) || !std::isfinite(depth)) continue;
      const std::size_t at = row_start + static_cast<std::size_t>(col);
      if (depth < depth_[at]) {
        depth_[at] = depth;
        items_[at] = id;
      }
    }
  }
}

void clip_to_near(std::span<const glm::dvec3> polygon, double near, std::vector<glm::dvec3>& out) {
  out.clear();
  const std::size_t n = polygon.size();
  for (std::size_t k = 0; k < n; ++k) {
    const glm::dvec3& a = polygon[k];
    const glm::dvec3& b = polygon[(k + 1) % n];
    const bool a_in = a.z >= near, b_in = b.z >= near;
    if (a_in) out.push_back(a);
    if (a_in != b_in) {
      const double t = (near - a.z) / (b.z - a.z);
      glm::dvec3 p = a + t * (b - a);
      p.z = near;  // exactly on the plane, so the projection divides by near, never by less
      out.push_back(p);
    }
  }
}

}  // namespace radbake::formfactor::hemicube
