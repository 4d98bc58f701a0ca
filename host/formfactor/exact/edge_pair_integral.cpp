#include "formfactor/exact/edge_pair_integral.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <limits>

#include <glm/geometric.hpp>

#include "formfactor/exact/gauss_legendre.h"

namespace radbake::formfactor::exact {
namespace {

// Below this |e_p · e_q| the pair's weight is negligible (and it is exactly 0 for the perpendicular
// edges of axis-aligned grids, the commonest case).
constexpr double kPerpendicularDot = 1e-14;
// Below this |e_p × e_q|² (an angle of 1e-12) the edges are treated as parallel: the closed form is
// then off by about the angle, relative.
constexpr double kParallelCross2 = 1e-24;
// Pieces shorter than this fraction of the outer edge are integrated as they are: a log
// singularity at a touching point contributes an error of order (length)² there.
constexpr double kMinPieceFraction = 1e-5;
constexpr int kPieceCapacity = 256;
// Parallel edges closer than this fraction of their lengths are collinear: a rounding residue of a
// shared edge (after a rotation, say) would otherwise cost four arctangents that contribute
// nothing (the snapped term 2ud·atan(u/d) is at most π·d·L).
constexpr double kCollinearFraction = 1e-13;

// The double antiderivative of ln(u² + d²) in u, without its polynomial part −3u²/2 (added back as
// −3 Lp Lq by the caller: dropping it keeps the large, cancelling terms out of the corner sum).
// inverse_d is 1/d (unused when d = 0), hoisted because the four corners share d.
double parallel_primitive(double u, double d, double inverse_d) {
  const double r2 = u * u + d * d;
  if (r2 == 0.0) return 0.0;  // the limit of ½ u² ln u² at a shared endpoint
  double value = 0.5 * (u * u - d * d) * std::log(r2);
  if (d > 0.0) value += 2.0 * u * d * std::atan(u * inverse_d);
  return value;
}

// Parallel (or antiparallel) edges at perpendicular distance d: with τ the position of q's points
// along p's axis, ∫∫ f(s − τ) dτ ds is minus the corner sum of the double antiderivative.
double parallel_pair(const Edge& p, const Edge& q, double dot) {
  const glm::dvec3 w = q.start - p.start;
  const double a = glm::dot(w, p.direction);
  double d = glm::length(w - a * p.direction);
  if (d < kCollinearFraction * (p.length + q.length)) d = 0.0;
  const double t_end = dot > 0.0 ? a + q.length : a - q.length;
  const double tau1 = std::min(a, t_end), tau2 = std::max(a, t_end);
  const double lp = p.length;
  const double inverse_d = d > 0.0 ? 1.0 / d : 0.0;
  const double corners = parallel_primitive(lp - tau2, d, inverse_d) - parallel_primitive(lp - tau1, d, inverse_d) -
                         parallel_primitive(-tau2, d, inverse_d) + parallel_primitive(-tau1, d, inverse_d);
  return dot * (-corners - 3.0 * lp * q.length);
}

// ∫ ln((t − a)² + h²) dt's antiderivative at t − a = u, without its −2u (the caller adds back −2 Lq).
double line_primitive(double u, double h) {
  const double r2 = u * u + h * h;
  if (r2 == 0.0) return 0.0;
  double value = u * std::log(r2);
  if (h > 0.0) value += 2.0 * h * std::atan(u / h);
  return value;
}

// The inner integral over q for the point P(s), as a function of s: a(s) is the position of the
// point's projection along q, h(s) its distance from q's line.
struct InnerIntegral {
  double a0, a1;      // a(s) = a0 + s a1
  glm::dvec3 c0, c1;  // (P(s) − Q0) × e_q = c0 + s c1, so h(s) = |c0 + s c1|
  double lq;

  double operator()(double s) const {
    const double a = a0 + s * a1;
    const double h = glm::length(c0 + s * c1);
    return line_primitive(lq - a, h) - line_primitive(-a, h);
  }
};

// The Bernstein ellipse parameter of the complex point z with respect to the interval [s0, s1]: 1 on
// the interval, growing with distance. Gauss–Legendre's error on the interval falls like ρ^(−2n).
double ellipse_parameter(std::complex<double> z, double s0, double s1) {
  const std::complex<double> zeta = (2.0 * z - (s0 + s1)) / (s1 - s0);
  const double r = std::abs(zeta + std::sqrt(zeta * zeta - 1.0));
  return std::max(r, 1.0 / r);
}

double gauss_legendre_piece(const InnerIntegral& g, const GaussLegendreRule& rule, double s0, double s1) {
  const double mid = 0.5 * (s0 + s1), half = 0.5 * (s1 - s0);
  double sum = 0.0;
  for (std::size_t i = 0; i < rule.node.size(); ++i) sum += rule.weight[i] * g(mid + half * rule.node[i]);
  return sum * half;
}

double general_pair(const Edge& p, const Edge& q, double dot, const ContourQuadrature& quadrature) {
  const glm::dvec3 w = p.start - q.start;
  const InnerIntegral g{glm::dot(w, q.direction), dot, glm::cross(w, q.direction), glm::cross(p.direction, q.direction),
                        q.length};

  // Where the integrand over s is not analytic, in the upper half of the complex s plane: P(s) at
  // complex distance zero from either endpoint of q (ln r² and atan), and h(s)² = 0 (h's branch point,
  // at the closest approach of the two lines).
  std::array<std::complex<double>, 3> singular;
  const glm::dvec3 to_end = w - q.length * q.direction;
  singular[0] = {-glm::dot(p.direction, w), glm::length(glm::cross(w, p.direction))};
  singular[1] = {-glm::dot(p.direction, to_end), glm::length(glm::cross(to_end, p.direction))};
  const double c1c1 = glm::dot(g.c1, g.c1);
  singular[2] = {-glm::dot(g.c0, g.c1) / c1c1, glm::length(glm::cross(g.c0, g.c1)) / c1c1};

  const double min_ellipse = quadrature.min_ellipse;
  // Split a piece whose worst singularity lies at (or beyond) one end so that the far part's ellipse
  // just clears min_ellipse: with κ = (ρ + 1/ρ)/2, an end singularity at 0 and a piece [σL, L], the
  // parameter is ρ exactly when σ = (κ − 1)/(κ + 1). A margin keeps the far part from being split again.
  const double kappa = 0.5 * (min_ellipse + 1.0 / min_ellipse);
  const double grade = std::min(0.5, (kappa - 1.0) / (kappa + 1.0) + 0.02);
  const double min_length = kMinPieceFraction * p.length;
  const int max_pieces = std::clamp(quadrature.max_pieces, 1, kPieceCapacity);
  const GaussLegendreRule rule = gauss_legendre(quadrature.order);

  struct Piece {
    double s0, s1;
  };
  std::array<Piece, kPieceCapacity> stack;
  std::size_t top = 0;
  stack[top++] = {0.0, p.length};
  int pieces = 1;
  double integral = 0.0;
  while (top > 0) {
    const Piece piece = stack[--top];
    const double length = piece.s1 - piece.s0;
    double worst = std::numeric_limits<double>::infinity();
    std::complex<double> where;
    for (const std::complex<double>& z : singular) {
      const double rho = ellipse_parameter(z, piece.s0, piece.s1);
      if (rho < worst) worst = rho, where = z;
    }
    if (worst >= min_ellipse || length <= min_length || pieces >= max_pieces) {
      integral += gauss_legendre_piece(g, rule, piece.s0, piece.s1);
      continue;
    }
    // Split at the singularity's real part when it is well inside, else grade toward the nearer end.
    const double c = where.real();
    double split;
    if (c > piece.s0 + grade * length && c < piece.s1 - grade * length) split = c;
    else if (c - piece.s0 < piece.s1 - c) split = piece.s0 + grade * length;
    else split = piece.s1 - grade * length;
    stack[top++] = {piece.s0, split};
    stack[top++] = {split, piece.s1};
    ++pieces;
  }
  return dot * (integral - 2.0 * p.length * q.length);
}

}  // namespace

Edge make_edge(const glm::dvec3& from, const glm::dvec3& to) {
  const glm::dvec3 d = to - from;
  const double length = glm::length(d);
  return {from, length > 0.0 ? d / length : glm::dvec3(0.0), length};
}

double edge_pair_log_integral(const Edge& p, const Edge& q, const ContourQuadrature& quadrature) {
  const double dot = glm::dot(p.direction, q.direction);
  if (std::fabs(dot) < kPerpendicularDot) return 0.0;
  const glm::dvec3 cross = glm::cross(p.direction, q.direction);
  if (glm::dot(cross, cross) < kParallelCross2) return parallel_pair(p, q, dot);
  return general_pair(p, q, dot, quadrature);
}

}  // namespace radbake::formfactor::exact
