// Form factors by ray casting with Embree 3: for each unordered pair of patches once,
//
//     F_ij = (1/N) Σ_k  F(dA_k → j) · V_k,
//
// over N stratified (jittered √N × √N) sample points p_k on patch i. F(dA_k → j) is the exact
// unoccluded point-to-polygon factor (the contour formula of formfactor/exact), so occluders are
// the only thing sampled: V_k is the visible fraction of j seen from p_k, from N segments to j's own
// N jittered points (one rtcOccluded16 packet per point at N = 16), each segment weighted by the
// point-to-point kernel cos θ_i cos θ_j / r² so that the fraction is that of the kernel, not of
// the area. V_k is exactly 1 with nothing in the way and exactly 0 when everything is hidden.
// F_ji is then A_i F_ij / A_j, so A_i F_ij = A_j F_ji holds to rounding.
//
// Costs N² rays per pair that sees each other (N per sample point). Unoccluded, the error is that
// of the stratified quadrature of a smooth kernel over i, falling like 1/N (1.1 % mean at N = 16
// for unit squares at gap 1, 0.27 % at 64). Pairs facing away from each other (either wholly on or
// behind the other's plane) are 0 without a ray; pairs that straddle a plane are sampled on their
// parts in front of it.
#pragma once

#include <cstdint>
#include <functional>

#include "formfactor/patch_geometry.h"

namespace radbake::formfactor {

struct RaycastOptions {
  // Sample points on each patch of a pair: a perfect square (k × k strata), ≥ 1. Each point of i
  // casts one segment to each point of j, so a pair costs samples_per_pair² rays; 16 fills one
  // rtcOccluded16 packet per point.
  int samples_per_pair = 16;
  // Each pair's random numbers come from (seed, i, j) alone: the same seed gives the same matrix,
  // whatever the thread count.
  std::uint32_t seed = 1;
  // Worker threads; 0 uses std::thread::hardware_concurrency().
  int threads = 0;
  // Called with the fraction of pairs done (non-decreasing, 1 at the end), from worker threads but
  // never from two at once.
  std::function<void(double)> progress;
};

struct RaycastStats {
  int samples_per_pair = 0;
  int threads = 0;
  double seconds = 0.0;                 // wall time of the whole computation, the BVH build included
  double build_seconds = 0.0;           // building Embree's scene
  std::uint64_t pairs = 0;              // unordered pairs i < j: n(n − 1)/2
  std::uint64_t pairs_facing_away = 0;  // of which zero by the plane test, without rays
  std::uint64_t pairs_traced = 0;       // of which cast at least one ray
  std::uint64_t rays = 0;               // shadow rays cast
  double pairs_per_second() const { return seconds > 0.0 ? static_cast<double>(pairs) / seconds : 0.0; }
  double rays_per_second() const { return seconds > 0.0 ? static_cast<double>(rays) / seconds : 0.0; }
};

// Dense F for every patch of the scene, occluders blocking. Throws std::invalid_argument for
// samples_per_pair not a positive perfect square or negative threads, std::runtime_error when
// Embree fails.
FormFactorMatrix raycast_form_factors(const FormFactorScene& scene, const RaycastOptions& options = {},
                                      RaycastStats* stats = nullptr);

}  // namespace radbake::formfactor
