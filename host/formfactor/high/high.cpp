#include "formfactor/high/high.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "formfactor/exact/gauss_legendre.h"
#include "formfactor/exact/polygon_to_polygon.h"
#include "formfactor/high/blocker_index.h"
#include "formfactor/high/clipped_visibility.h"
#include "formfactor/raycast/occlusion_scene.h"
#include "formfactor/raycast/pair_estimator.h"
#include "formfactor/row_scheduler.h"

namespace radbake::formfactor {
namespace {

// What touches a pair's region within this share of the scene's size does not enter it: far above
// the rounding of vertices on a shared plane (~1e-16 of the scene), far below any real blocker.
constexpr double kRelativeBlockerTolerance = 1e-9;

// One thread's tools: the visibility estimator (which counts its rays) and its own pair counts.
struct Worker {
  raycast::PairEstimator visibility;
  high::ClippedVisibility clipped;
  std::vector<high::BlockerTriangle> blockers;  // clip: the pair's candidates
  std::uint64_t exchanging = 0, traced = 0;
};

}  // namespace

FormFactorMatrix high_form_factors(const FormFactorScene& scene, const HighOptions& options, HighStats* stats) {
  if (!raycast::is_perfect_square(options.samples_per_pair))
    throw std::invalid_argument("high samples_per_pair must be a positive perfect square (k × k strata), not " +
                                std::to_string(options.samples_per_pair));
  if (options.visibility == HighVisibility::clip &&
      std::lround(std::sqrt(static_cast<double>(options.samples_per_pair))) > exact::kMaxGaussLegendreOrder)
    throw std::invalid_argument("high clip visibility takes at most " + std::to_string(exact::kMaxGaussLegendreOrder) +
                                "² points, not " + std::to_string(options.samples_per_pair));
  if (options.threads < 0) throw std::invalid_argument("high threads must be 0 (all) or more");
  const exact::ContourQuadrature& q = options.quadrature;
  if (q.order < 1 || q.order > exact::kMaxGaussLegendreOrder || !(q.min_ellipse > 1.0))
    throw std::invalid_argument("high quadrature needs an order of 1.." + std::to_string(exact::kMaxGaussLegendreOrder) +
                                " and min_ellipse > 1, not order " + std::to_string(q.order));
  const auto start = std::chrono::steady_clock::now();

  const int n = static_cast<int>(scene.patches.size());
  FormFactorMatrix f;
  f.patch_count = n;
  f.values.assign(static_cast<std::size_t>(n) * static_cast<std::size_t>(n), 0.0);

  const double scale = scene_diagonal(scene);
  const raycast::OcclusionScene occlusion(scene, scale, options.threads);
  const high::BlockerIndex blockers(scene, kRelativeBlockerTolerance * scale);
  std::vector<raycast::PreparedPatch> prepared;
  prepared.reserve(scene.patches.size());
  for (const PatchPolygon& p : scene.patches) prepared.emplace_back(p);

  std::mutex workers_mutex;
  std::vector<std::shared_ptr<Worker>> workers;
  for_each_row(
      n, resolve_threads(options.threads), options.progress,
      [&] {
        auto worker = std::make_shared<Worker>(
            Worker{raycast::PairEstimator(prepared, occlusion, options.samples_per_pair, options.seed, scale),
                   high::ClippedVisibility(prepared, options.samples_per_pair, scale, kRelativeBlockerTolerance * scale),
                   {}});
        {
          const std::lock_guard lock(workers_mutex);
          workers.push_back(worker);
        }
        // Row i computes the pairs (i, j > i) and writes F_ij and F_ji: each entry has one writer.
        const bool clip = options.visibility == HighVisibility::clip;
        return [worker, &f, &scene, &prepared, &blockers, &q, n, clip](int i) {
          const std::size_t si = static_cast<std::size_t>(i);
          const exact::PreparedPolygon& pi = prepared[si].polygon;
          for (int j = i + 1; j < n; ++j) {
            const std::size_t sj = static_cast<std::size_t>(j);
            const exact::PreparedPolygon& pj = prepared[sj].polygon;
            // A patch without area exchanges nothing (see exact_matrix.cpp): no kernel, no ray.
            if (!(scene.patches[si].area > 0) || !(scene.patches[sj].area > 0)) continue;
            double af = exact::area_form_factor(pi, pj, q);
            if (af == 0.0) continue;
            ++worker->exchanging;
            if (clip) {
              blockers.candidates(pi.vertices(), pi.plane(), i, pj.vertices(), pj.plane(), j, worker->blockers);
              if (!worker->blockers.empty()) {
                ++worker->traced;
                af *= worker->clipped.visible_fraction(i, j, worker->blockers);
              }
            } else if (blockers.may_block(pi.vertices(), pi.plane(), i, pj.vertices(), pj.plane(), j)) {
              ++worker->traced;
              af *= worker->visibility.visible_fraction(i, j);
            }
            f(i, j) = af / scene.patches[si].area;
            f(j, i) = af / scene.patches[sj].area;
          }
        };
      },
      [n](int i) { return static_cast<double>(n - 1 - i); });

  if (stats) {
    *stats = HighStats{};
    stats->pairs = static_cast<std::uint64_t>(n) * static_cast<std::uint64_t>(std::max(n - 1, 0)) / 2;
    for (const auto& w : workers) {
      stats->pairs_exchanging += w->exchanging;
      stats->pairs_traced += w->traced;
      stats->rays += w->visibility.counters().rays;
      stats->clip_points += w->clipped.points_evaluated();
    }
    stats->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  return f;
}

}  // namespace radbake::formfactor
