// The high method's two visibilities on the open Cornell shell with its two blocks (issue 16's side
// by side with View3D: the unit cube without its front, walls cut 8 × 8, the closed Cornell box's
// blocks on whole floor cells; 376 patches), each run on one thread: time, traced pairs, rays or
// clip points, the largest row sum, and the median and 90th-percentile relative error of F_ij on
// 200 partly occluded pairs (V in (0.02, 0.98) by clip at 4 points, every 1/200th of them in index
// order) against the independent estimate: the ray caster's pair estimator at 32 × 32 jittered
// points on each patch (1,024² Embree rays a pair, computed once per run, about 20 s).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>

#include "formfactor/exact_matrix.h"
#include "formfactor/method.h"
#include "formfactor/raycast/occlusion_scene.h"
#include "formfactor/raycast/pair_estimator.h"

namespace radbake::bench {
namespace {

PatchPolygon cell(const glm::dvec3& o, const glm::dvec3& u, const glm::dvec3& v) {
  PatchPolygon p;
  p.vertices = {o, o + u, o + u + v, o + v};
  p.normal = glm::normalize(glm::cross(u, v));
  p.area = glm::length(glm::cross(u, v));
  p.centroid = o + 0.5 * (u + v);
  return p;
}

void cells(FormFactorScene& s, const glm::dvec3& o, const glm::dvec3& u, const glm::dvec3& v, int nu, int nv) {
  for (int b = 0; b < nv; ++b)
    for (int a = 0; a < nu; ++a)
      s.patches.push_back(cell(o + (double(a) / nu) * u + (double(b) / nv) * v, u / double(nu), v / double(nv)));
}

void block(FormFactorScene& s, double x0, double x1, double z0, double z1, double h) {
  const auto n = [](double d) { return static_cast<int>(std::lround(d * 8)); };
  cells(s, {x0, h, z0}, {0, 0, z1 - z0}, {x1 - x0, 0, 0}, n(z1 - z0), n(x1 - x0));  // top, +y
  cells(s, {x0, 0, z0}, {0, 0, z1 - z0}, {0, h, 0}, n(z1 - z0), n(h));              // −x
  cells(s, {x1, 0, z0}, {0, h, 0}, {0, 0, z1 - z0}, n(h), n(z1 - z0));              // +x
  cells(s, {x0, 0, z0}, {0, h, 0}, {x1 - x0, 0, 0}, n(h), n(x1 - x0));              // −z
  cells(s, {x0, 0, z1}, {x1 - x0, 0, 0}, {0, h, 0}, n(x1 - x0), n(h));              // +z
}

const FormFactorScene& open_cornell_blocks() {
  static const FormFactorScene s = [] {
    FormFactorScene r;
    cells(r, {0, 0, 0}, {0, 0, 1}, {1, 0, 0}, 8, 8);  // floor, +y
    cells(r, {0, 1, 0}, {1, 0, 0}, {0, 0, 1}, 8, 8);  // ceiling, −y
    cells(r, {0, 0, 0}, {0, 1, 0}, {0, 0, 1}, 8, 8);  // x = 0, +x
    cells(r, {1, 0, 0}, {0, 0, 1}, {0, 1, 0}, 8, 8);  // x = 1, −x
    cells(r, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 8, 8);  // back, +z
    block(r, 0.5, 0.75, 0.125, 0.375, 0.25);          // short
    block(r, 0.125, 0.375, 0.5, 0.75, 0.5);           // tall
    return r;
  }();
  return s;
}

struct Reference {
  std::vector<std::pair<int, int>> pairs;
  std::vector<double> factor;
};

const Reference& reference() {
  static const Reference r = [] {
    const FormFactorScene& s = open_cornell_blocks();
    const FormFactorMatrix exact = exact_unoccluded_form_factors(s);
    FormFactorMethod clip;
    clip.name = "high";
    clip.visibility = "clip";
    clip.samples = 4;
    const FormFactorMatrix f = compute_form_factors(s, clip);
    std::vector<std::pair<int, int>> partly;
    for (int i = 0; i < f.patch_count; ++i)
      for (int j = i + 1; j < f.patch_count; ++j)
        if (exact(i, j) > 0.0 && f(i, j) > 0.02 * exact(i, j) && f(i, j) < 0.98 * exact(i, j)) partly.emplace_back(i, j);
    const double scale = scene_diagonal(s);
    const formfactor::raycast::OcclusionScene occlusion(s, scale, 0);
    std::vector<formfactor::raycast::PreparedPatch> prepared;
    for (const PatchPolygon& p : s.patches) prepared.emplace_back(p);
    formfactor::raycast::PairEstimator estimator(prepared, occlusion, 1024, 7, scale);
    Reference out;
    const std::size_t n = 200, stride = partly.size() / n;
    for (std::size_t k = 0; k < n; ++k) {
      out.pairs.push_back(partly[k * stride]);
      out.factor.push_back(estimator.estimate(partly[k * stride].first, partly[k * stride].second));
    }
    return out;
  }();
  return r;
}

// arg 0: samples (rays: per patch; clip: per cell).
void BM_OpenCornellBlocksVisibility(benchmark::State& state, const char* visibility) {
  const FormFactorScene& s = open_cornell_blocks();
  const Reference& ref = reference();
  FormFactorMethod m;
  m.name = "high";
  m.visibility = visibility;
  m.samples = static_cast<int>(state.range(0));
  m.threads = 1;
  FormFactorRunStats stats;
  FormFactorMatrix f;
  for (auto _ : state) f = compute_form_factors(s, m, {}, &stats);
  std::vector<double> errors;
  for (std::size_t k = 0; k < ref.pairs.size(); ++k)
    errors.push_back(std::fabs(f(ref.pairs[k].first, ref.pairs[k].second) - ref.factor[k]) / ref.factor[k]);
  std::sort(errors.begin(), errors.end());
  double max_row = 0.0;
  for (int i = 0; i < f.patch_count; ++i) {
    double row = 0.0;
    for (int j = 0; j < f.patch_count; ++j) row += f(i, j);
    max_row = std::max(max_row, row);
  }
  state.counters["seconds"] = stats.seconds;
  state.counters["pairs_traced"] = static_cast<double>(stats.pairs_traced);
  state.counters["rays"] = static_cast<double>(stats.rays);
  state.counters["clip_points"] = static_cast<double>(stats.clip_points);
  state.counters["max_row_minus_1"] = max_row - 1.0;
  state.counters["median_error"] = errors[errors.size() / 2];
  state.counters["p90_error"] = errors[errors.size() * 9 / 10];
}
BENCHMARK_CAPTURE(BM_OpenCornellBlocksVisibility, clip, "clip")
    ->Arg(1)
    ->Arg(4)
    ->Arg(16)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);
BENCHMARK_CAPTURE(BM_OpenCornellBlocksVisibility, rays, "rays")
    ->Arg(16)
    ->Arg(64)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);

}  // namespace
}  // namespace radbake::bench
