// The accurate method (the `high` preset): for each unordered pair of patches once,
//
//     A_i F_ij = A_j F_ji = (exact unoccluded A_i F_ij) · V_ij,
//
// the first factor the double contour integral of formfactor/exact (closed forms for shared edges,
// the same numbers as exact-unoccluded to the last bit), V_ij the pair's visibility. V_ij is exactly
// 1, at no cost, unless the conservative test of blocker_index.h finds a triangle (of an occluder or
// of another patch: blocks are solved patches too) that could stand between the two; only then is
// it computed, in one of two ways:
//   - clip: exact shadow clipping at adaptive Gauss–Legendre points of the smaller
//     patch, √N × √N per cell (clipped_visibility.h), as View3D does; deterministic, no rays;
//   - rays (the default): Embree rays, the ray caster's kernel-weighted visible fraction over √N × √N jittered
//     points on each patch (formfactor/raycast: its occlusion scene, samplers and random numbers).
// So the factor is exact wherever nothing intervenes (every pair of an empty convex room), exactly
// 0 where the blockers hide everything (a floor patch under a block), never above the unoccluded
// factor, and elsewhere carries only the visibility's error (clip: of the outer quadrature; rays:
// sampling), never that of the kernel. README "Visibility" has the measurements behind the default.
#pragma once

#include <cstdint>
#include <functional>

#include "formfactor/exact/edge_pair_integral.h"
#include "formfactor/patch_geometry.h"

namespace radbake::formfactor {

enum class HighVisibility { clip, rays };

struct HighOptions {
  HighVisibility visibility = HighVisibility::rays;
  exact::ContourQuadrature quadrature{};  // of the unoccluded factor
  // A perfect square. clip: Gauss–Legendre points on the smaller patch of a pair; rays: sample
  // points per patch, so that a pair that needs rays casts samples_per_pair² of them.
  int samples_per_pair = 16;
  std::uint32_t seed = 1;  // rays: the visibility samples come from (seed, i, j) alone; clip: unused
  int threads = 0;         // 0: every core; never changes the numbers
  // Fraction of pairs done (non-decreasing, 1 at the end), from worker threads, never two at once.
  std::function<void(double)> progress;
};

struct HighStats {
  double seconds = 0.0;                // wall time, the Embree and blocker builds included
  std::uint64_t pairs = 0;             // unordered pairs i < j
  std::uint64_t pairs_exchanging = 0;  // of which the unoccluded factor is > 0
  std::uint64_t pairs_traced = 0;      // of which the blocker test sent to rays
  std::uint64_t rays = 0;
  std::uint64_t clip_points = 0;  // clip: source points whose visible factor was computed
  double pairs_per_second() const { return seconds > 0.0 ? static_cast<double>(pairs) / seconds : 0.0; }
  double rays_per_second() const { return seconds > 0.0 ? static_cast<double>(rays) / seconds : 0.0; }
};

// Dense F, reciprocal to the last bit (F_ij = a/A_i, F_ji = a/A_j from one a). Throws
// std::invalid_argument for samples_per_pair not a positive perfect square, negative threads or a
// quadrature outside its ranges, std::runtime_error when Embree fails.
FormFactorMatrix high_form_factors(const FormFactorScene& scene, const HighOptions& options = {}, HighStats* stats = nullptr);

}  // namespace radbake::formfactor
