#include "formfactor/raycast/raycast.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "formfactor/raycast/occlusion_scene.h"
#include "formfactor/raycast/pair_estimator.h"
#include "formfactor/row_scheduler.h"

namespace radbake::formfactor {
FormFactorMatrix raycast_form_factors(const FormFactorScene& scene, const RaycastOptions& options, RaycastStats* stats) {
  if (!raycast::is_perfect_square(options.samples_per_pair))
    throw std::invalid_argument("raycast samples_per_pair must be a positive perfect square (k × k strata), not " +
                                std::to_string(options.samples_per_pair));
  if (options.threads < 0) throw std::invalid_argument("raycast threads must be 0 (all) or more");
  const auto start = std::chrono::steady_clock::now();

  const int n = static_cast<int>(scene.patches.size());
  FormFactorMatrix f;
  f.patch_count = n;
  f.values.assign(static_cast<std::size_t>(n) * static_cast<std::size_t>(n), 0.0);

  const double scale = scene_diagonal(scene);
  const int threads = formfactor::resolve_threads(options.threads);
  const raycast::OcclusionScene occlusion(scene, scale, options.threads);
  const double build_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  std::vector<raycast::PreparedPatch> prepared;
  prepared.reserve(scene.patches.size());
  for (const PatchPolygon& p : scene.patches) prepared.emplace_back(p);

  // Each thread's estimator, kept so that its counters can be summed at the end.
  std::mutex estimators_mutex;
  std::vector<std::shared_ptr<raycast::PairEstimator>> estimators;
  formfactor::for_each_row(
      n, threads, options.progress,
      [&] {
        auto estimator = std::make_shared<raycast::PairEstimator>(prepared, occlusion, options.samples_per_pair, options.seed,
                                                                  scale);
        {
          const std::lock_guard lock(estimators_mutex);
          estimators.push_back(estimator);
        }
        // Row i computes every pair (i, j > i) once and writes both F_ij and F_ji: each element of
        // F belongs to exactly one pair, so threads never write the same memory.
        return [estimator, &f, &scene, n](int i) {
          const double area_i = scene.patches[static_cast<std::size_t>(i)].area;
          for (int j = i + 1; j < n; ++j) {
            const double fij = estimator->estimate(i, j);
            const double area_j = scene.patches[static_cast<std::size_t>(j)].area;
            f(i, j) = fij;
            f(j, i) = area_j > 0.0 ? area_i * fij / area_j : 0.0;
          }
        };
      },
      [n](int i) { return static_cast<double>(n - 1 - i); });

  if (stats) {
    *stats = RaycastStats{};
    stats->samples_per_pair = options.samples_per_pair;
    stats->threads = std::min(threads, std::max(n, 1));
    stats->build_seconds = build_seconds;
    stats->pairs = static_cast<std::uint64_t>(n) * static_cast<std::uint64_t>(std::max(n - 1, 0)) / 2;
    for (const auto& e : estimators) {
      stats->pairs_facing_away += e->counters().facing_away;
      stats->pairs_traced += e->counters().traced;
      stats->rays += e->counters().rays;
    }
    stats->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  return f;
}

}  // namespace radbake::formfactor
