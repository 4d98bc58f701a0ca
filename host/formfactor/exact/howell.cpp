// Howell's closed forms, evaluated in long double (x86-64: a 64-bit mantissa, about three more
// decimal digits than double) because the corner sums below cancel heavily for small, distant
// rectangles and an oracle must be better than what it checks.
#include "formfactor/exact/howell.h"

#include <cmath>
#include <numbers>

namespace radbake::formfactor::exact::howell {
namespace {

using Real = long double;
constexpr Real kPi = std::numbers::pi_v<long double>;

// Every input is widened explicitly, once, before any arithmetic.
constexpr Real wide(double x) { return static_cast<Real>(x); }

// Ehlert and Smith's corner function for parallel rectangles, u = x − ξ and v = y − η the offsets
// along the two in-plane axes and z the gap (the 1/2π is applied by the caller).
Real parallel_corner(Real u, Real v, Real z) {
  const Real z2 = z * z;
  const Real su = std::sqrt(u * u + z2);  // > 0: z > 0
  const Real sv = std::sqrt(v * v + z2);
  return v * su * std::atan(v / su) + u * sv * std::atan(u / sv) - z2 / 2 * std::log(u * u + v * v + z2);
}

// Ehlert and Smith's corner function for perpendicular rectangles: x and ξ the two distances from
// the common axis, v = y − η the offset along it. At x = ξ = v = 0 (two corners on the axis) every
// term has the limit 0.
Real perpendicular_corner(Real x, Real xi, Real v) {
  const Real d2 = x * x + xi * xi;
  const Real r2 = d2 + v * v;
  if (r2 == 0) return 0;
  const Real d = std::sqrt(d2);
  const Real atan_term = d > 0 ? v * d * std::atan(v / d) : 0;
  return atan_term - (d2 - v * v) / 4 * std::log(r2);
}

}  // namespace

double parallel_opposed_rectangles(double a, double b, double c) {
  const Real x = wide(a) / wide(c), y = wide(b) / wide(c);
  const Real x2 = x * x, y2 = y * y;
  const Real sx = std::sqrt(1 + x2), sy = std::sqrt(1 + y2);
  const Real braces = std::log(std::sqrt((1 + x2) * (1 + y2) / (1 + x2 + y2))) + x * sy * std::atan(x / sy) +
                      y * sx * std::atan(y / sx) - x * std::atan(x) - y * std::atan(y);
  return static_cast<double>(2 / (kPi * x * y) * braces);
}

double perpendicular_rectangles_shared_edge(double l, double w, double h) {
  const Real W = wide(w) / wide(l), H = wide(h) / wide(l);
  const Real W2 = W * W, H2 = H * H, S = W2 + H2;
  const Real a = W * std::atan(1 / W) + H * std::atan(1 / H) - std::sqrt(S) * std::atan(1 / std::sqrt(S));
  // The logarithm of the product, taken term by term so no power overflows.
  const Real log_product = std::log((1 + W2) * (1 + H2) / (1 + S)) + W2 * std::log(W2 * (1 + S) / ((1 + W2) * S)) +
                           H2 * std::log(H2 * (1 + S) / ((1 + H2) * S));
  return static_cast<double>((a + log_product / 4) / (kPi * W));
}

double coaxial_disks(double r1, double r2, double h) {
  const Real R1 = wide(r1) / wide(h), R2 = wide(r2) / wide(h);
  const Real X = 1 + (1 + R2 * R2) / (R1 * R1);
  const Real ratio = R2 / R1;
  return static_cast<double>((X - std::sqrt(X * X - 4 * ratio * ratio)) / 2);
}

double element_to_coaxial_disk(double r, double h) {
  const Real r2 = wide(r) * wide(r);
  return static_cast<double>(r2 / (r2 + wide(h) * wide(h)));
}

double element_to_parallel_rectangle_corner(double a, double b, double c) {
  const Real A = wide(a) / wide(c), B = wide(b) / wide(c);
  const Real sa = std::sqrt(1 + A * A), sb = std::sqrt(1 + B * B);
  return static_cast<double>((A / sa * std::atan(B / sa) + B / sb * std::atan(A / sb)) / (2 * kPi));
}

double parallel_rectangles(Interval x1, Interval y1, Interval x2, Interval y2, double gap) {
  const Real xs[2] = {wide(x1.lo), wide(x1.hi)}, ys[2] = {wide(y1.lo), wide(y1.hi)};
  const Real xis[2] = {wide(x2.lo), wide(x2.hi)}, etas[2] = {wide(y2.lo), wide(y2.hi)};
  Real sum = 0;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      for (int k = 0; k < 2; ++k)
        for (int l = 0; l < 2; ++l) {
          const Real sign = ((i + j + k + l) % 2 == 0) ? 1 : -1;
          sum += sign * parallel_corner(xs[i] - xis[l], ys[j] - etas[k], wide(gap));
        }
  const Real area1 = (xs[1] - xs[0]) * (ys[1] - ys[0]);
  return static_cast<double>(sum / (2 * kPi * area1));
}

double perpendicular_rectangles(Interval x1, Interval y1, Interval z2, Interval y2) {
  const Real xs[2] = {wide(x1.lo), wide(x1.hi)}, ys[2] = {wide(y1.lo), wide(y1.hi)};
  const Real xis[2] = {wide(z2.lo), wide(z2.hi)}, etas[2] = {wide(y2.lo), wide(y2.hi)};
  Real sum = 0;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      for (int k = 0; k < 2; ++k)
        for (int l = 0; l < 2; ++l) {
          const Real sign = ((i + j + k + l) % 2 == 0) ? 1 : -1;
          sum += sign * perpendicular_corner(xs[i], xis[l], ys[j] - etas[k]);
        }
  const Real area1 = (xs[1] - xs[0]) * (ys[1] - ys[0]);
  return static_cast<double>(sum / (2 * kPi * area1));
}

}  // namespace radbake::formfactor::exact::howell
