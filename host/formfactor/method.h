// One way in to every form-factor method: the name the CLI and the bake use, the knobs, the text that
// keys the cache, and the computation. New methods are added here and nowhere else.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "formfactor/patch_geometry.h"

namespace radbake {

struct FormFactorMethod {
  std::string name = "raycast";  // one of form_factor_method_names()
  int resolution = 128;          // hemicube: pixels across the top face
  int samples = 16;              // raycast, high: sample points per patch of a pair (a perfect square)
  // high: how a pair that something may occlude gets its visibility: "rays" (Embree, `samples` per
  // patch) or "clip" (exact shadow clipping at adaptive Gauss–Legendre points of the smaller patch,
  // `samples` per cell). rays stays the default until the presets are measured with clip (README
  // "Visibility": on the open shell with blocks clip at 4 points is 12× as accurate as rays at 64
  // at 0.4 of its time, and 5× the time of rays at 16; the furnished rooms are not yet measured).
  std::string visibility = "rays";
  std::uint32_t seed = 1;    // raycast, high: seed of the jittered samples
  int quadrature_order = 8;  // high: Gauss–Legendre points per piece of the contour integral
  int threads = 0;           // 0: every core; never changes the numbers
};

// "raycast", "hemicube", "high", "exact-unoccluded"
const std::vector<std::string>& form_factor_method_names();
// high's visibility: "clip", "rays"
const std::vector<std::string>& high_visibility_names();
// For --help: what each method does and costs.
std::string form_factor_method_help();

// Everything that changes the numbers, as text for the cache key: the name and the parameters the
// method reads (threads never).
std::string form_factor_method_key(const FormFactorMethod& method);

// What a computation measured, for reports; fields a method does not have stay 0.
struct FormFactorRunStats {
  double seconds = 0;
  std::uint64_t rays = 0;
  std::uint64_t pairs = 0;
  std::uint64_t pairs_traced = 0;  // raycast, high: pairs that cast rays (high: the blocker test found something)
  std::uint64_t clip_points = 0;   // high with clip visibility: source points whose shadows were clipped
};

// Throws std::invalid_argument for an unknown method or bad parameters, and for exact-unoccluded on a
// scene with occluders (it would ignore them).
FormFactorMatrix compute_form_factors(const FormFactorScene& scene, const FormFactorMethod& method,
                                      const std::function<void(double)>& progress = {}, FormFactorRunStats* stats = nullptr);

}  // namespace radbake
