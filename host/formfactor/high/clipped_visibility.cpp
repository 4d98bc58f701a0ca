#include "formfactor/high/clipped_visibility.h"

#include <algorithm>
#include <cmath>

#include "formfactor/exact/gauss_legendre.h"
#include "formfactor/exact/half_space_clip.h"
#include "formfactor/raycast/polygon_sampler.h"

namespace radbake::formfactor::high {
namespace {

// As the ray caster's pair estimator: vertices this close (relative to the scene) to the other
// patch's plane count as on it.
constexpr double kRelativePlaneTolerance = 1e-12;

// Adaptive quadrature: a cell is split into four while its rule and its quarters' rules differ by
// more than this share of the pair's unoccluded integral (per unit of the cell's area share), at
// most kMaxDepth levels (cells of 1/2^kMaxDepth the source's side). Chosen on the open Cornell
// shell with its blocks (README "Visibility"): at 2 × 2 points, 1e-3 and 3 levels give a median
// 1.1e-3 against the 32 × 32-ray estimate, whose own noise floor there is 8e-4; 1e-5 and 5 levels
// reach that floor at five times the points.
constexpr double kRelativeTolerance = 1e-3;

}  // namespace

ClippedVisibility::ClippedVisibility(std::span<const raycast::PreparedPatch> patches, int points, double scale, double tolerance)
    : patches_(patches),
      order_(static_cast<int>(std::lround(std::sqrt(static_cast<double>(points))))),
      plane_tolerance_(kRelativePlaneTolerance * scale),
      clipper_(tolerance) {}

ClippedVisibility::Sums ClippedVisibility::rule(const raycast::PolygonSampler& sampler, const glm::dvec3& normal,
                                                std::span<const BlockerPolygon> blockers, double s0, double t0, double size) {
  const exact::GaussLegendreRule gl = exact::gauss_legendre(order_);
  Sums sums;
  for (int a = 0; a < order_; ++a)
    for (int b = 0; b < order_; ++b) {
      const double s = s0 + size * 0.5 * (1.0 + gl.node[static_cast<std::size_t>(a)]);
      const double t = t0 + size * 0.5 * (1.0 + gl.node[static_cast<std::size_t>(b)]);
      // GL weights sum to 2 per axis: a quarter of the product times the cell's share of the patch.
      const double w = 0.25 * size * size * gl.weight[static_cast<std::size_t>(a)] * gl.weight[static_cast<std::size_t>(b)];
      const ShadowClipper::PointFactors f = clipper_.factors(sampler.point(s, t), normal, blockers);
      sums.visible += w * f.visible;
      sums.unoccluded += w * f.unoccluded;
    }
  points_evaluated_ += static_cast<std::uint64_t>(order_) * static_cast<std::uint64_t>(order_);
  return sums;
}

ClippedVisibility::Sums ClippedVisibility::refine(const raycast::PolygonSampler& sampler, const glm::dvec3& normal,
                                                  std::span<const BlockerPolygon> blockers, double s0, double t0, double size,
                                                  const Sums& coarse, double tolerance, int depth) {
  const double half = 0.5 * size;
  Sums quarter[4];
  Sums fine;
  for (int k = 0; k < 4; ++k) {
    quarter[k] = rule(sampler, normal, blockers, s0 + half * (k % 2), t0 + half * (k / 2), half);
    fine.visible += quarter[k].visible;
    fine.unoccluded += quarter[k].unoccluded;
  }
  // The cell's share of the error budget goes with its area.
  if (depth + 1 >= kMaxDepth || std::fabs(fine.visible - coarse.visible) <= tolerance * size * size) return fine;
  Sums sum;
  for (int k = 0; k < 4; ++k) {
    const Sums r = refine(sampler, normal, blockers, s0 + half * (k % 2), t0 + half * (k / 2), half, quarter[k], tolerance,
                          depth + 1);
    sum.visible += r.visible;
    sum.unoccluded += r.unoccluded;
  }
  return sum;
}

double ClippedVisibility::visible_fraction(int i, int j, std::span<const BlockerTriangle> blockers) {
  const raycast::PreparedPatch& pi = patches_[static_cast<std::size_t>(i)];
  const raycast::PreparedPatch& pj = patches_[static_cast<std::size_t>(j)];
  // V is symmetric; the smaller patch as the source keeps the outer quadrature's cells small.
  const bool i_is_source = pi.polygon.area() <= pj.polygon.area();
  const raycast::PreparedPatch& source = i_is_source ? pi : pj;
  const raycast::PreparedPatch& target = i_is_source ? pj : pi;
  // Only the parts in front of each other's planes exchange anything.
  exact::clip_to_front(source.polygon.vertices(), target.polygon.plane(), plane_tolerance_, source_);
  exact::clip_to_front(target.polygon.vertices(), source.polygon.plane(), plane_tolerance_, target_);
  if (source_.size() < 3 || target_.size() < 3) return 1.0;  // no exchange: nothing to hide
  clipper_.set_target(target_, target.polygon.plane());
  // Each patch the index found blocks as its whole convex polygon (half the clipping of its two
  // triangles, and no seam between them); an occluder's triangles as they are.
  owners_.clear();
  polygons_.clear();
  for (const BlockerTriangle& t : blockers) {
    if (t.owner < 0) polygons_.push_back(t.corners);
    else owners_.push_back(t.owner);
  }
  std::sort(owners_.begin(), owners_.end());
  owners_.erase(std::unique(owners_.begin(), owners_.end()), owners_.end());
  for (std::int32_t o : owners_) polygons_.push_back(patches_[static_cast<std::size_t>(o)].polygon.vertices());
  const raycast::PolygonSampler sampler(source_);
  const Sums coarse = rule(sampler, source.normal, polygons_, 0.0, 0.0, 1.0);
  const Sums sums = refine(sampler, source.normal, polygons_, 0.0, 0.0, 1.0, coarse, kRelativeTolerance * coarse.unoccluded, 0);
  return sums.unoccluded > 0.0 ? std::min(1.0, sums.visible / sums.unoccluded) : 1.0;
}

}  // namespace radbake::formfactor::high
