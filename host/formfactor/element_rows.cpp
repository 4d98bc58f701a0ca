#include "formfactor/element_rows.h"

#include <chrono>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>

#include "formfactor/exact/gauss_legendre.h"
#include "formfactor/exact/polygon_to_polygon.h"
#include "formfactor/high/blocker_index.h"
#include "formfactor/raycast/occlusion_scene.h"
#include "formfactor/raycast/pair_estimator.h"
#include "formfactor/row_scheduler.h"

namespace radbake::formfactor {
namespace {

constexpr double kRelativeBlockerTolerance = 1e-9;  // as high.cpp's: touching is not blocking

struct Worker {
  raycast::PairEstimator visibility;
  std::uint64_t exchanging = 0, traced = 0;
};

void check(const FormFactorScene& patches, const std::vector<PatchPolygon>& elements, const std::vector<int>& parent,
           const ElementRowOptions& options) {
  if (!raycast::is_perfect_square(options.samples_per_pair))
    throw std::invalid_argument("element rows: samples_per_pair must be a positive perfect square, not " +
                                std::to_string(options.samples_per_pair));
  if (options.threads < 0) throw std::invalid_argument("element rows: threads must be 0 (all) or more");
  const exact::ContourQuadrature& q = options.quadrature;
  if (q.order < 1 || q.order > exact::kMaxGaussLegendreOrder || !(q.min_ellipse > 1.0))
    throw std::invalid_argument("element rows: quadrature order must be 1.." + std::to_string(exact::kMaxGaussLegendreOrder));
  if (parent.size() != elements.size())
    throw std::invalid_argument("element rows: " + std::to_string(parent.size()) + " parents for " +
                                std::to_string(elements.size()) + " elements");
  for (std::size_t e = 0; e < parent.size(); ++e)
    if (parent[e] < 0 || static_cast<std::size_t>(parent[e]) >= patches.patches.size())
      throw std::invalid_argument("element rows: element " + std::to_string(e) + " has parent " + std::to_string(parent[e]) +
                                  " of " + std::to_string(patches.patches.size()) + " patches");
}

}  // namespace

ElementRows element_form_factors(const FormFactorScene& patches, const std::vector<PatchPolygon>& elements,
                                 const std::vector<int>& parent, const ElementRowOptions& options, ElementRowStats* stats) {
  check(patches, elements, parent, options);
  const auto start = std::chrono::steady_clock::now();
  const int np = static_cast<int>(patches.patches.size());
  const int ne = static_cast<int>(elements.size());
  ElementRows rows;
  rows.element_count = ne;
  rows.patch_count = np;
  rows.values.assign(static_cast<std::size_t>(ne) * static_cast<std::size_t>(np), 0.0);

  // One scene of both levels: patch s is id s, element e is id np + e.
  FormFactorScene both = patches;
  both.patches.insert(both.patches.end(), elements.begin(), elements.end());
  const double scale = scene_diagonal(both);
  const raycast::OcclusionScene occlusion(both, scale, options.threads);
  const high::BlockerIndex blockers(both, kRelativeBlockerTolerance * scale);
  std::vector<raycast::PreparedPatch> prepared;
  prepared.reserve(both.patches.size());
  for (const PatchPolygon& p : both.patches) prepared.emplace_back(p);

  std::mutex workers_mutex;
  std::vector<std::shared_ptr<Worker>> workers;
  const exact::ContourQuadrature& q = options.quadrature;
  for_each_row(
      ne, resolve_threads(options.threads), options.progress,
      [&] {
        auto worker = std::make_shared<Worker>(
            Worker{raycast::PairEstimator(prepared, occlusion, options.samples_per_pair, options.seed, scale)});
        {
          const std::lock_guard lock(workers_mutex);
          workers.push_back(worker);
        }
        // Row e: its pairs with every patch; only this row's entries are written.
        return [worker, &rows, &both, &prepared, &blockers, &q, &parent, np](int e) {
          const int id = np + e;
          const std::size_t se = static_cast<std::size_t>(id);
          const exact::PreparedPolygon& pe = prepared[se].polygon;
          const double area = both.patches[se].area;
          if (!(area > 0)) return;
          double* row = rows.values.data() + static_cast<std::size_t>(e) * static_cast<std::size_t>(np);
          for (int s = 0; s < np; ++s) {
            if (s == parent[static_cast<std::size_t>(e)]) continue;  // its own patch: coplanar
            const std::size_t ss = static_cast<std::size_t>(s);
            if (!(both.patches[ss].area > 0)) continue;
            const exact::PreparedPolygon& ps = prepared[ss].polygon;
            double af = exact::area_form_factor(pe, ps, q);
            if (af == 0.0) continue;
            ++worker->exchanging;
            if (blockers.may_block(ps.vertices(), ps.plane(), s, pe.vertices(), pe.plane(), id)) {
              ++worker->traced;
              af *= worker->visibility.visible_fraction(s, id);  // the estimator's pairs are i < j
            }
            row[s] = af / area;
          }
        };
      },
      [np](int) { return static_cast<double>(np); });

  if (stats) {
    *stats = ElementRowStats{};
    stats->pairs = static_cast<std::uint64_t>(ne) * static_cast<std::uint64_t>(np);
    for (const auto& w : workers) {
      stats->pairs_exchanging += w->exchanging;
      stats->pairs_traced += w->traced;
      stats->rays += w->visibility.counters().rays;
    }
    stats->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  return rows;
}

FormFactorMatrix patch_matrix_from_rows(const ElementRows& rows, const std::vector<PatchPolygon>& elements,
                                        const std::vector<int>& parent, const FormFactorScene& patches) {
  const int np = rows.patch_count;
  if (static_cast<std::size_t>(np) != patches.patches.size() || static_cast<std::size_t>(rows.element_count) != elements.size() ||
      parent.size() != elements.size())
    throw std::invalid_argument("patch matrix from rows: the rows, elements and patches do not match");
  FormFactorMatrix f;
  f.patch_count = np;
  f.values.assign(static_cast<std::size_t>(np) * static_cast<std::size_t>(np), 0.0);
  for (int e = 0; e < rows.element_count; ++e) {
    const int p = parent[static_cast<std::size_t>(e)];
    const double weight = elements[static_cast<std::size_t>(e)].area / patches.patches[static_cast<std::size_t>(p)].area;
    for (int s = 0; s < np; ++s) f(p, s) += weight * rows(e, s);
  }
  return f;
}

}  // namespace radbake::formfactor
