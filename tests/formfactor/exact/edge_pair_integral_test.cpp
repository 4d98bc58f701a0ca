// One term of the double contour integral against independent references: elementary closed forms
// for collinear edges, tensor Gauss–Legendre where the integrand is smooth, and a Duffy
// transformation (which removes the singularity) where the edges touch.
#include "formfactor/exact/edge_pair_integral.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include <glm/geometric.hpp>

#include "formfactor/exact/gauss_legendre.h"

namespace radbake::formfactor::exact {
namespace {

// (e_p·e_q) ∫∫ ln r² by a tensor rule: for edges well apart only.
double tensor_reference(const Edge& p, const Edge& q) {
  const GaussLegendreRule rule = gauss_legendre(64);
  double sum = 0.0;
  for (std::size_t a = 0; a < rule.node.size(); ++a)
    for (std::size_t b = 0; b < rule.node.size(); ++b) {
      const glm::dvec3 x = p.start + (rule.node[a] + 1) / 2 * p.length * p.direction;
      const glm::dvec3 y = q.start + (rule.node[b] + 1) / 2 * q.length * q.direction;
      sum += rule.weight[a] * rule.weight[b] * std::log(glm::dot(x - y, x - y));
    }
  return glm::dot(p.direction, q.direction) * sum * p.length * q.length / 4;
}

// (e_p·e_q) ∫_0^a ∫_0^b ln(s² + t² − 2st cos θ) dt ds for edges leaving one vertex at angle θ.
// Duffy: on each half of the square, x² factors out of r², leaving 2 ln x (whose weighted integral
// is exact: ∫_0^1 x ln x dx = −¼) plus a smooth function of the other variable.
double touching_reference(double a, double b, double cos_theta) {
  const GaussLegendreRule rule = gauss_legendre(64);
  double smooth = 0.0;
  for (std::size_t k = 0; k < rule.node.size(); ++k) {
    const double y = (rule.node[k] + 1) / 2;
    smooth += rule.weight[k] / 2 *
              (std::log(a * a + b * b * y * y - 2 * a * b * y * cos_theta) +
               std::log(a * a * y * y + b * b - 2 * a * b * y * cos_theta));
  }
  return cos_theta * a * b * (-1.0 + 0.5 * smooth);
}

TEST(EdgePairIntegral, PerpendicularEdgesContributeNothing) {
  EXPECT_EQ(edge_pair_log_integral(make_edge({0, 0, 0}, {1, 0, 0}), make_edge({0, 0, 1}, {0, 1, 1})), 0.0);
}

TEST(EdgePairIntegral, ASharedEdgeHasItsClosedForm) {
  // The same edge run both ways (two polygons meeting along it): −∫∫ ln (s − t)² = −(2L² ln L − 3L²).
  for (double length : {1.0, 2.0, 0.1}) {
    const Edge p = make_edge({0, 0, 0}, {length, 0, 0});
    const Edge q = make_edge({length, 0, 0}, {0, 0, 0});
    EXPECT_NEAR(edge_pair_log_integral(p, q), -(2 * length * length * std::log(length) - 3 * length * length),
                1e-15 * (1 + length * length))
        << length;
  }
}

TEST(EdgePairIntegral, CollinearEdgesAreAdditiveOverPiecesOfEither) {
  // Overlapping, touching and disjoint collinear pieces all go through the closed form.
  const Edge p = make_edge({0, 0, 0}, {2, 0, 0});
  const Edge whole = make_edge({3, 0, 0}, {-1, 0, 0});
  const Edge parts[] = {make_edge({3, 0, 0}, {2, 0, 0}), make_edge({2, 0, 0}, {0.5, 0, 0}), make_edge({0.5, 0, 0}, {-1, 0, 0})};
  double sum = 0.0;
  for (const Edge& q : parts) sum += edge_pair_log_integral(p, q);
  EXPECT_NEAR(edge_pair_log_integral(p, whole), sum, 1e-14);
  // Disjoint collinear edges have a smooth integrand: the tensor rule is a reference.
  const Edge far = make_edge({5, 0, 0}, {3.5, 0, 0});
  EXPECT_NEAR(edge_pair_log_integral(p, far), tensor_reference(p, far), 1e-13);
}

TEST(EdgePairIntegral, ParallelOffsetEdgesMatchTheTensorRule) {
  const Edge p = make_edge({0, 0, 0}, {1, 0, 0});
  const Edge q = make_edge({1.5, 0.7, 0.4}, {0.2, 0.7, 0.4});
  EXPECT_NEAR(edge_pair_log_integral(p, q), tensor_reference(p, q), 1e-13);
}

TEST(EdgePairIntegral, SeparatedSkewEdgesMatchTheTensorRule) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> coord(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    // Braces, so that the draws are sequenced left to right.
    const glm::dvec3 a{coord(rng), coord(rng), coord(rng)}, b{coord(rng), coord(rng), coord(rng)};
    const glm::dvec3 shift{2.5, coord(rng), coord(rng)};
    const Edge p = make_edge(a, b);
    const Edge q = make_edge(b + shift, a + shift + glm::dvec3{0.3, coord(rng), coord(rng)});
    const double reference = tensor_reference(p, q);
    EXPECT_NEAR(edge_pair_log_integral(p, q), reference, 1e-12 * (1 + std::fabs(reference))) << trial;
  }
}

TEST(EdgePairIntegral, EdgesTouchingAtAVertexConvergeAsTheOrderRises) {
  // Two edges leaving the origin at 60°, lengths 1 and 1.7.
  const double cos_theta = 0.5;
  const glm::dvec3 e2(cos_theta, std::sqrt(1 - cos_theta * cos_theta), 0);
  const Edge p = make_edge({0, 0, 0}, {1, 0, 0});
  const Edge q = make_edge({0, 0, 0}, 1.7 * e2);
  const double reference = touching_reference(1.0, 1.7, cos_theta);
  double previous = std::numeric_limits<double>::infinity();
  for (int order : {1, 2, 3, 4, 6, 8}) {
    const double error = std::fabs(edge_pair_log_integral(p, q, {.order = order}) - reference);
    EXPECT_LT(error, previous) << order;
    previous = error;
  }
  EXPECT_LT(previous, 1e-10 * std::fabs(reference));
  // Either edge may be the outer one, and either end the touching one.
  const Edge q_reversed = make_edge(1.7 * e2, {0, 0, 0});
  EXPECT_NEAR(edge_pair_log_integral(q, p), reference, 1e-10 * std::fabs(reference));
  EXPECT_NEAR(edge_pair_log_integral(p, q_reversed), -reference, 1e-10 * std::fabs(reference));
}

TEST(EdgePairIntegral, AVertexInTheMiddleOfTheOtherEdgeIsGradedFromBothSides) {
  // q starts at the middle of p (a T-junction), at 45° out of p's line: split p there and each half
  // touches q at a vertex.
  const double c = std::sqrt(0.5);
  const Edge p = make_edge({-1, 0, 0}, {1.5, 0, 0});
  const Edge q = make_edge({0, 0, 0}, {c, 0, c});
  const double right = touching_reference(1.5, 1.0, c);  // p's part [0, 1.5] leaves the junction along +x
  const double left = touching_reference(1.0, 1.0, -c);  // p's part [−1, 0], reversed, leaves along −x
  // The left half runs toward the junction: reversing it flips the sign of its term.
  const double reference = right - left;
  EXPECT_NEAR(edge_pair_log_integral(p, q), reference, 1e-10 * std::fabs(reference));
}

TEST(EdgePairIntegral, NearlyParallelCloseEdgesStayAccurate) {
  // Tilted by 1e-4 rad, a hundredth of their length apart: the integrand is smooth on the scale of
  // the edges except near the other edge's endpoints, where the pieces are graded.
  const Edge p = make_edge({0, 0, 0}, {1, 0, 0});
  const Edge q = make_edge({1.2, 0.01, 0}, {0.2, 0.01 + 1e-4, 0});
  const double exact_parallel = edge_pair_log_integral(p, make_edge({1.2, 0.01, 0}, {0.2, 0.01, 0}));
  const double tilted = edge_pair_log_integral(p, q);
  const double tilted_high = edge_pair_log_integral(p, q, {.order = 24, .min_ellipse = 8.0, .max_pieces = 256});
  EXPECT_NEAR(tilted, tilted_high, 1e-10 * std::fabs(tilted_high));
  // And close to the parallel closed form, by about the tilt.
  EXPECT_NEAR(tilted, exact_parallel, 1e-3 * std::fabs(exact_parallel));
}

}  // namespace
}  // namespace radbake::formfactor::exact
