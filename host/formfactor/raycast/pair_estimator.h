// One thread's estimator of F_ij for pairs i < j (see raycast.h for the estimate itself). Holds
// the scratch a pair needs, so a thread makes one and reuses it for every pair it is handed, and
// counts the rays it casts.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "formfactor/exact/prepared_polygon.h"
#include "formfactor/patch_geometry.h"
#include "formfactor/raycast/occlusion_scene.h"
#include "formfactor/raycast/polygon_sampler.h"

namespace radbake::formfactor::raycast {

// What every pair needs of a patch, made once per patch.
struct PreparedPatch {
  explicit PreparedPatch(const PatchPolygon& p) : polygon(p.vertices), sampler(p.vertices), normal(p.normal) {}
  exact::PreparedPolygon polygon;
  PolygonSampler sampler;
  glm::dvec3 normal;
};

struct PairCounters {
  std::uint64_t facing_away = 0;
  std::uint64_t traced = 0;
  std::uint64_t rays = 0;
};

// samples_per_pair as the estimator takes it: a positive perfect square (k × k strata).
bool is_perfect_square(int samples);

class PairEstimator {
 public:
  // samples: a perfect square. `scale`: the scene's size, for the plane tolerance. All references
  // must outlive the estimator.
  PairEstimator(std::span<const PreparedPatch> patches, const OcclusionScene& occlusion, int samples, std::uint32_t seed,
                double scale);

  // F_ij, i < j, for the directed pair i → j (the caller derives F_ji by reciprocity).
  double estimate(int i, int j);

  // The kernel-weighted visible fraction of the pair from the same samples as estimate(): the
  // estimate over its unoccluded counterpart, Σ_k F(dA_k → j) V_k / Σ_k F(dA_k → j). Exactly 1 when
  // no ray is blocked, 0 when every one is; 1 when no sample sees j at all (nothing was found in
  // the way). What the high method multiplies the exact area-to-area factor by.
  double visible_fraction(int i, int j);

  const PairCounters& counters() const { return counters_; }

 private:
  // The sums over the sample points on i of one pair: Σ kernel · visible share and Σ kernel, and
  // the share of i's area they stand for (all 0 for a pair that cannot see itself).
  struct SampleSums {
    double visible = 0.0, unoccluded = 0.0, area_share = 0.0;
  };
  SampleSums sample(int i, int j);

  std::span<const PreparedPatch> patches_;
  const OcclusionScene& occlusion_;
  int strata_;  // per side: samples = strata²
  int samples_;
  std::uint32_t seed_;
  double plane_tolerance_;
  PairCounters counters_;
  // Scratch, capacity reused from pair to pair.
  std::vector<glm::dvec3> clipped_i_, clipped_j_, kernel_scratch_;
  std::vector<glm::dvec3> from_, targets_;  // the jittered sample points on i and on j
  std::vector<glm::dvec3> packet_from_;     // one packet's origins (all the same point of i)
  std::vector<std::uint8_t> blocked_;
};

}  // namespace radbake::formfactor::raycast
