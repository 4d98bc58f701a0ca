#include "formfactor/raycast/pair_estimator.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <span>

#include <glm/geometric.hpp>

#include "formfactor/exact/half_space_clip.h"
#include "formfactor/exact/point_to_polygon.h"
#include "formfactor/exact/polygon_plane.h"
#include "formfactor/raycast/pair_random.h"

namespace radbake::formfactor::raycast {
namespace {

// Vertices this close (relative to the scene) to a plane count as on it: a neighbour sharing an
// edge touches the plane without straddling it.
constexpr double kRelativePlaneTolerance = 1e-12;

// k × k jittered points of `sampler`, stratum (a, b) at index b·k + a, into `out`.
void jittered(const PolygonSampler& sampler, int k, PairRandom& random, std::vector<glm::dvec3>& out) {
  out.clear();
  for (int b = 0; b < k; ++b)
    for (int a = 0; a < k; ++a) {
      const double s = (a + random.open_unit()) / k;
      const double t = (b + random.open_unit()) / k;
      out.push_back(sampler.point(s, t));
    }
}

}  // namespace

bool is_perfect_square(int samples) {
  if (samples < 1) return false;
  const int k = static_cast<int>(std::lround(std::sqrt(static_cast<double>(samples))));
  return k * k == samples;
}

PairEstimator::PairEstimator(std::span<const PreparedPatch> patches, const OcclusionScene& occlusion, int samples,
                             std::uint32_t seed, double scale)
    : patches_(patches),
      occlusion_(occlusion),
      strata_(static_cast<int>(std::lround(std::sqrt(static_cast<double>(samples))))),
      samples_(samples),
      seed_(seed),
      plane_tolerance_(kRelativePlaneTolerance * scale) {}

double PairEstimator::estimate(int i, int j) {
  const SampleSums s = sample(i, j);
  return s.area_share * s.visible / samples_;
}

double PairEstimator::visible_fraction(int i, int j) {
  const SampleSums s = sample(i, j);
  return s.unoccluded > 0.0 ? s.visible / s.unoccluded : 1.0;
}

PairEstimator::SampleSums PairEstimator::sample(int i, int j) {
  const PreparedPatch& pi = patches_[static_cast<std::size_t>(i)];
  const PreparedPatch& pj = patches_[static_cast<std::size_t>(j)];
  if (pi.polygon.area() == 0.0 || pj.polygon.area() == 0.0) return {};

  // Only the part of each patch in front of the other's plane takes part (cos θ > 0 on both ends).
  // Wholly on or behind: zero without rays. Straddling: sample the clipped part, so that no sample
  // is spent where the kernel is 0 and no segment ends on the hidden side.
  using exact::PlaneSide;
  const PlaneSide side_j = exact::plane_side(pj.polygon.vertices(), pi.polygon.plane(), plane_tolerance_);
  const PlaneSide side_i = exact::plane_side(pi.polygon.vertices(), pj.polygon.plane(), plane_tolerance_);
  if (side_j == PlaneSide::behind_or_on || side_i == PlaneSide::behind_or_on) {
    ++counters_.facing_away;
    return {};
  }
  PolygonSampler clipped_sampler_i, clipped_sampler_j;
  const PolygonSampler* sampler_i = &pi.sampler;
  const PolygonSampler* sampler_j = &pj.sampler;
  double area_share = 1.0;  // of i, in front of j's plane
  if (side_i == PlaneSide::straddles) {
    exact::clip_to_front(pi.polygon.vertices(), pj.polygon.plane(), plane_tolerance_, clipped_i_);
    if (clipped_i_.size() < 3) return {};
    area_share = exact::polygon_area(clipped_i_) / pi.polygon.area();
    clipped_sampler_i = PolygonSampler(clipped_i_);
    sampler_i = &clipped_sampler_i;
  }
  if (side_j == PlaneSide::straddles) {
    exact::clip_to_front(pj.polygon.vertices(), pi.polygon.plane(), plane_tolerance_, clipped_j_);
    if (clipped_j_.size() < 3) return {};
    clipped_sampler_j = PolygonSampler(clipped_j_);
    sampler_j = &clipped_sampler_j;
  }

  // The pair's random numbers, always drawn in the same order: points on i, then points on j.
  PairRandom random(seed_, static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j));
  jittered(*sampler_i, strata_, random, from_);
  jittered(*sampler_j, strata_, random, targets_);

  SampleSums sums;
  sums.area_share = area_share;
  bool traced = false;
  blocked_.resize(OcclusionScene::kMaxPacket);
  for (const glm::dvec3& p : from_) {
    // The exact unoccluded kernel; a sample that sees none of j needs no ray.
    const double kernel = exact::point_to_polygon(p, pi.normal, pj.polygon, kernel_scratch_);
    if (kernel <= 0.0) continue;
    // The visible share of the kernel: segments to every point on j, each weighted by the
    // point-to-point kernel cos θ_i cos θ_j / r² (what that point's stratum of j, all of equal
    // area, contributes from p), so that a shadow over the part of j that p sees head-on counts
    // for more than one over a grazing part. Exactly 1 unoccluded and 0 fully hidden.
    double seen = 0.0, total = 0.0;
    for (std::size_t first = 0; first < targets_.size(); first += OcclusionScene::kMaxPacket) {
      const std::size_t count = std::min(OcclusionScene::kMaxPacket, targets_.size() - first);
      packet_from_.assign(count, p);
      const std::span<const glm::dvec3> to(targets_.data() + first, count);
      occlusion_.blocked(packet_from_, to, i, j, blocked_);
      for (std::size_t k = 0; k < count; ++k) {
        const glm::dvec3 d = to[k] - p;
        const double r2 = glm::dot(d, d);
        const double w = std::max(0.0, glm::dot(pi.normal, d)) * std::max(0.0, -glm::dot(pj.normal, d)) / (r2 * r2);
        total += w;
        if (!blocked_[k]) seen += w;
      }
    }
    traced = true;
    counters_.rays += targets_.size();
    // All weights 0 only for points of j on i's plane or p on j's plane, which the clipping and the
    // open jitter keep away; the kernel then says what p sees.
    sums.visible += kernel * (total > 0.0 ? seen / total : 1.0);
    sums.unoccluded += kernel;
  }
  if (traced) ++counters_.traced;
  return sums;
}

}  // namespace radbake::formfactor::raycast
