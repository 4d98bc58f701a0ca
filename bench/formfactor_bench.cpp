// Form-factor figures (never asserted in tests), every method on the same scenes:
//   - error against time on parallel unit squares at gap 1 (each cut k × k), on the open Cornell
//     shell (five walls of the unit cube cut cells × cells: 320, 1,280 and 5,120 patches; median
//     and worst pair error against the exact offset-rectangle formulas) and on a closed Cornell box
//     with two blocks (the unit cube closed, blocks on the patch grid: every patch the blocks do not
//     cover has row sum 1, so the row-sum error is the method's);
//   - pairs/s and rays/s of raycast and high on the project's Cornell box file on one and two
//     threads, against the raw Embree packet-query rate (16-wide rtcOccluded between facing patches
//     of the same scene) measured in the same run.
// The 5,120-patch and largest closed-box cases run only with RADBAKE_BENCH_LARGE=1 in the
// environment (they take minutes); everything else keeps the default run short.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "formfactor/cull.h"
#include "formfactor/exact/axis_rectangles.h"
#include "formfactor/exact_matrix.h"
#include "formfactor/from_mesh.h"
#include "formfactor/method.h"
#include "formfactor/raycast/occlusion_scene.h"
#include "formfactor/raycast/polygon_sampler.h"
#include "scene/load_scene.h"
#include "scene/mesher.h"

namespace radbake::bench {
namespace {

using formfactor::exact::AxisRectangle;

const bool kLarge = std::getenv("RADBAKE_BENCH_LARGE") != nullptr;

// The rectangle cut into cells of side `step` (its sides are multiples of it).
void cut(const AxisRectangle& r, double step, std::vector<AxisRectangle>& out) {
  const int nu = static_cast<int>(std::lround(r.u.length() / step)), nv = static_cast<int>(std::lround(r.v.length() / step));
  for (int a = 0; a < nu; ++a)
    for (int b = 0; b < nv; ++b)
      out.push_back({r.normal_axis,
                     r.offset,
                     r.facing,
                     {r.u.lo + a * step, r.u.lo + (a + 1) * step},
                     {r.v.lo + b * step, r.v.lo + (b + 1) * step}});
}

// The walls of the unit cube facing inward, cut cells × cells; the front (z = 1) only when closed.
std::vector<AxisRectangle> cube(int cells, bool closed) {
  std::vector<AxisRectangle> patches;
  for (int axis = 0; axis < 3; ++axis)
    for (bool high : {false, true}) {
      if (axis == 2 && high && !closed) continue;  // the open front
      cut({axis, high ? 1.0 : 0.0, high ? -1 : 1, {0, 1}, {0, 1}}, 1.0 / cells, patches);
    }
  return patches;
}

// A block [x0, x1] × [0, h] × [z0, z1] standing on the floor y = 0 (y up, as in the Cornell box),
// its five faces outward, cut into cells of side `step`.
void add_block(double x0, double x1, double z0, double z1, double h, double step, std::vector<AxisRectangle>& out) {
  cut({1, h, 1, {z0, z1}, {x0, x1}}, step, out);  // top: axis y, u along z, v along x
  cut({0, x0, -1, {0, h}, {z0, z1}}, step, out);  // −x: u along y, v along z
  cut({0, x1, 1, {0, h}, {z0, z1}}, step, out);   // +x
  cut({2, z0, -1, {x0, x1}, {0, h}}, step, out);  // −z: u along x, v along y
  cut({2, z1, 1, {x0, x1}, {0, h}}, step, out);   // +z
}

// The closed Cornell box on a grid of cells × cells per wall (cells a multiple of 8): a short and a
// tall block on footprints of whole floor cells.
std::vector<AxisRectangle> closed_cornell(int cells) {
  std::vector<AxisRectangle> patches = cube(cells, true);
  const double step = 1.0 / cells;
  add_block(0.5, 0.75, 0.125, 0.375, 0.25, step, patches);  // short
  add_block(0.125, 0.375, 0.5, 0.75, 0.5, step, patches);   // tall
  return patches;
}

// Unit squares at gap 1, each cut k × k: the bottom facing up, the top facing down.
std::vector<AxisRectangle> parallel_squares(int k) {
  std::vector<AxisRectangle> patches;
  cut({2, 0.0, 1, {0, 1}, {0, 1}}, 1.0 / k, patches);
  cut({2, 1.0, -1, {0, 1}, {0, 1}}, 1.0 / k, patches);
  return patches;
}

FormFactorScene scene_of(const std::vector<AxisRectangle>& rectangles) {
  FormFactorScene s;
  for (const AxisRectangle& r : rectangles) {
    PatchPolygon p;
    const auto corners = r.corners();
    p.vertices.assign(corners.begin(), corners.end());
    p.area = r.area();
    p.centroid = 0.25 * (corners[0] + corners[1] + corners[2] + corners[3]);
    p.normal = glm::dvec3(0.0);
    p.normal[r.normal_axis] = r.facing;
    s.patches.push_back(std::move(p));
  }
  return s;
}

const FormFactorScene& cornell_file() {
  static const FormFactorScene s = [] {
    const scene::LoadResult loaded = scene::load_scene(RADBAKE_PROJECT_SCENES "/cornell-box.obj");
    return form_factor_scene(scene::mesh_scene(loaded.scene, {55.0}));
  }();
  return s;
}

// The method by name; `knob` is the hemicube's resolution or the sample count of raycast and high.
FormFactorMethod method_of(const std::string& name, int knob, int threads = 0) {
  FormFactorMethod m;
  m.name = name;
  if (name == "hemicube") m.resolution = knob;
  else m.samples = knob;
  m.threads = threads;
  return m;
}

// Median and worst relative error of A_i F_ij against the offset-rectangle formulas, pairs i < j
// that exchange anything.
void report_pair_errors(benchmark::State& state, const std::vector<AxisRectangle>& rectangles, const FormFactorMatrix& f) {
  std::vector<double> errors;
  for (int i = 0; i < f.patch_count; ++i)
    for (int j = i + 1; j < f.patch_count; ++j) {
      const AxisRectangle& a = rectangles[static_cast<std::size_t>(i)];
      const double exact = formfactor::exact::axis_rectangles_area_form_factor(a, rectangles[static_cast<std::size_t>(j)]);
      if (exact > 0) errors.push_back(std::abs(f(i, j) * a.area() - exact) / exact);
    }
  if (errors.empty()) return;
  std::sort(errors.begin(), errors.end());
  state.counters["median_pair_error"] = errors[errors.size() / 2];
  state.counters["worst_pair_error"] = errors.back();
}

void report_time(benchmark::State& state, int patches, double seconds) {
  state.counters["patches"] = patches;
  state.counters["seconds"] = seconds;
  state.counters["pairs_per_second"] = 0.5 * patches * (patches - 1.0) / seconds;
}

// arg 0: cells per wall side; arg 1: Gauss–Legendre order of the contour quadrature.
void BM_ExactOpenShell(benchmark::State& state) {
  ExactMatrixOptions options;
  options.quadrature.order = static_cast<int>(state.range(1));
  const std::vector<AxisRectangle> rectangles = cube(static_cast<int>(state.range(0)), false);
  const FormFactorScene scene = scene_of(rectangles);
  FormFactorMatrix f;
  double seconds = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    f = exact_unoccluded_form_factors(scene, options);
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  report_time(state, f.patch_count, seconds);
  report_pair_errors(state, rectangles, f);
}
BENCHMARK(BM_ExactOpenShell)
    ->Apply([](benchmark::internal::Benchmark* b) {
      for (int cells : {8, 16}) b->Args({cells, 8});
      b->Args({16, 4});
      if (kLarge) b->Args({32, 8});
    })
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);

// Any method on the open shell. arg 0: cells; arg 1: resolution or samples.
void BM_OpenShell(benchmark::State& state, const char* name) {
  const std::vector<AxisRectangle> rectangles = cube(static_cast<int>(state.range(0)), false);
  const FormFactorScene scene = scene_of(rectangles);
  FormFactorMatrix f;
  FormFactorRunStats stats;
  for (auto _ : state) f = compute_form_factors(scene, method_of(name, static_cast<int>(state.range(1))), {}, &stats);
  report_time(state, f.patch_count, stats.seconds);
  report_pair_errors(state, rectangles, f);
  state.counters["rays"] = static_cast<double>(stats.rays);
}
void shell_sizes(benchmark::internal::Benchmark* b, std::vector<int> knobs, std::vector<int> large_knobs) {
  for (int cells : {8, 16})
    for (int k : knobs) b->Args({cells, k});
  if (kLarge)
    for (int k : large_knobs) b->Args({32, k});
  b->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
}
BENCHMARK_CAPTURE(BM_OpenShell, high, "high")->Apply([](auto* b) { shell_sizes(b, {16}, {16}); });
BENCHMARK_CAPTURE(BM_OpenShell, raycast, "raycast")->Apply([](auto* b) { shell_sizes(b, {4, 16}, {4}); });
BENCHMARK_CAPTURE(BM_OpenShell, hemicube, "hemicube")->Apply([](auto* b) { shell_sizes(b, {64, 128, 256}, {128}); });

// Any method on parallel squares cut k × k. arg 0: k; arg 1: resolution or samples. The factor
// between the two whole squares (Howell: 0.199824896) and the pair errors.
void BM_ParallelSquares(benchmark::State& state, const char* name) {
  const std::vector<AxisRectangle> rectangles = parallel_squares(static_cast<int>(state.range(0)));
  const FormFactorScene scene = scene_of(rectangles);
  FormFactorMatrix f;
  FormFactorRunStats stats;
  for (auto _ : state) f = compute_form_factors(scene, method_of(name, static_cast<int>(state.range(1))), {}, &stats);
  const int half = f.patch_count / 2;
  double flux = 0.0;
  for (int i = 0; i < half; ++i)
    for (int j = half; j < f.patch_count; ++j) flux += rectangles[static_cast<std::size_t>(i)].area() * f(i, j);
  report_time(state, f.patch_count, stats.seconds);
  state.counters["square_factor_error"] = std::abs(flux - 0.199824896) / 0.199824896;
  report_pair_errors(state, rectangles, f);
}
BENCHMARK_CAPTURE(BM_ParallelSquares, high, "high")->Args({8, 16})->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK_CAPTURE(BM_ParallelSquares, raycast, "raycast")
    ->ArgsProduct({{8}, {4, 16, 64}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);
BENCHMARK_CAPTURE(BM_ParallelSquares, hemicube, "hemicube")
    ->ArgsProduct({{8}, {32, 128, 512}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);

// Any method on the closed Cornell box with its blocks. arg 0: cells; arg 1: resolution or
// samples. Row-sum error over the patches left after culling (those wholly under a block).
void BM_ClosedCornell(benchmark::State& state, const char* name) {
  const FormFactorScene scene = scene_of(closed_cornell(static_cast<int>(state.range(0))));
  FormFactorMatrix f;
  FormFactorRunStats stats;
  for (auto _ : state) f = compute_form_factors(scene, method_of(name, static_cast<int>(state.range(1))), {}, &stats);
  const CullResult cull = cull_unseen_patches(scene, f);
  double mean = 0.0, worst = 0.0;
  for (int i = 0; i < cull.reduced.patch_count; ++i) {
    double row = 0.0;
    for (int j = 0; j < cull.reduced.patch_count; ++j) row += cull.reduced(i, j);
    mean += std::abs(row - 1.0) / cull.reduced.patch_count;
    worst = std::max(worst, std::abs(row - 1.0));
  }
  report_time(state, f.patch_count, stats.seconds);
  state.counters["mean_row_error"] = mean;
  state.counters["worst_row_error"] = worst;
  state.counters["culled"] = static_cast<double>(cull.culled.size());
  state.counters["rays"] = static_cast<double>(stats.rays);
}
void closed_sizes(benchmark::internal::Benchmark* b, std::vector<int> knobs) {
  for (int k : knobs) b->Args({8, k});
  if (kLarge)
    for (int k : knobs) b->Args({16, k});
  b->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
}
BENCHMARK_CAPTURE(BM_ClosedCornell, high, "high")->Apply([](auto* b) { closed_sizes(b, {4, 16}); });
BENCHMARK_CAPTURE(BM_ClosedCornell, raycast, "raycast")->Apply([](auto* b) { closed_sizes(b, {4, 16}); });
BENCHMARK_CAPTURE(BM_ClosedCornell, hemicube, "hemicube")->Apply([](auto* b) { closed_sizes(b, {64, 128, 256}); });

// The raw Embree rate on the Cornell box file: every 7th pair of patches that face each other,
// from each of 16 points of one to the 16 points of the other in 16-wide packets (the ray caster's
// query), on `threads` threads. The last measurement per thread count is kept, so that the
// method benchmarks compare against the figure of the same run.
std::map<int, double>& raw_rates() {
  static std::map<int, double> measured;
  return measured;
}

double measure_raw_packet_rays_per_second(int threads) {
  const FormFactorScene& s = cornell_file();
  const formfactor::raycast::OcclusionScene occlusion(s, scene_diagonal(s), 0);
  std::vector<std::vector<glm::dvec3>> points;
  for (const PatchPolygon& p : s.patches) {
    const formfactor::raycast::PolygonSampler sampler(p.vertices);
    std::vector<glm::dvec3> grid;
    for (int b = 0; b < 4; ++b)
      for (int a = 0; a < 4; ++a) grid.push_back(sampler.point((a + 0.5) / 4, (b + 0.5) / 4));
    points.push_back(std::move(grid));
  }
  std::vector<std::pair<int, int>> pairs;
  const int n = static_cast<int>(s.patches.size());
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; j += 7) {
      const PatchPolygon &a = s.patches[static_cast<std::size_t>(i)], &b = s.patches[static_cast<std::size_t>(j)];
      if (glm::dot(a.normal, b.centroid - a.centroid) > 0 && glm::dot(b.normal, a.centroid - b.centroid) > 0)
        pairs.emplace_back(i, j);
    }
  std::atomic<std::uint64_t> rays{0};
  auto work = [&](int t) {
    std::uint8_t blocked[16];
    std::uint64_t count = 0;
    for (std::size_t k = static_cast<std::size_t>(t); k < pairs.size(); k += static_cast<std::size_t>(threads)) {
      const auto& [i, j] = pairs[k];
      const auto& to = points[static_cast<std::size_t>(j)];
      for (const glm::dvec3& p : points[static_cast<std::size_t>(i)]) {
        const std::vector<glm::dvec3> from(16, p);
        occlusion.blocked(from, to, i, j, blocked);
        count += 16;
      }
      benchmark::DoNotOptimize(blocked);
    }
    rays += count;
  };
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work, t);
  work(0);
  for (std::thread& t : pool) t.join();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return raw_rates()[threads] = static_cast<double>(rays.load()) / seconds;
}

double raw_packet_rays_per_second(int threads) {
  const auto it = raw_rates().find(threads);
  return it != raw_rates().end() ? it->second : measure_raw_packet_rays_per_second(threads);
}

// arg 0: threads.
void BM_EmbreePacketRate(benchmark::State& state) {
  double rate = 0;
  for (auto _ : state) rate = measure_raw_packet_rays_per_second(static_cast<int>(state.range(0)));
  state.counters["rays_per_second"] = rate;
}
BENCHMARK(BM_EmbreePacketRate)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

// raycast or high on the Cornell box file (blocks as solved patches), 16 samples. arg 0: threads.
void BM_CornellRates(benchmark::State& state, const char* name) {
  const int threads = static_cast<int>(state.range(0));
  const FormFactorScene& s = cornell_file();
  FormFactorRunStats stats;
  for (auto _ : state) benchmark::DoNotOptimize(compute_form_factors(s, method_of(name, 16, threads), {}, &stats));
  const double raw = raw_packet_rays_per_second(threads);
  state.counters["patches"] = static_cast<double>(s.patches.size());
  state.counters["seconds"] = stats.seconds;
  state.counters["pairs_per_second"] = static_cast<double>(stats.pairs) / stats.seconds;
  state.counters["rays_per_second"] = static_cast<double>(stats.rays) / stats.seconds;
  state.counters["traced_share"] = static_cast<double>(stats.pairs_traced) / static_cast<double>(stats.pairs);
  state.counters["rays_vs_raw"] = static_cast<double>(stats.rays) / stats.seconds / raw;
}
BENCHMARK_CAPTURE(BM_CornellRates, raycast, "raycast")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);
BENCHMARK_CAPTURE(BM_CornellRates, high, "high")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

}  // namespace
}  // namespace radbake::bench
