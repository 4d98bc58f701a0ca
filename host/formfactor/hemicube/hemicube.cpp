#include "formfactor/hemicube/hemicube.h"

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "formfactor/hemicube/delta_factors.h"
#include "formfactor/hemicube/hemicube_renderer.h"
#include "formfactor/hemicube/matrix_checks.h"
#include "formfactor/row_scheduler.h"

namespace radbake::formfactor {

FormFactorMatrix hemicube_form_factors(const FormFactorScene& scene, const HemicubeOptions& options, HemicubeStats* stats) {
  if (options.resolution < 2 || options.resolution % 2 != 0)
    throw std::invalid_argument("hemicube resolution must be even and at least 2, not " + std::to_string(options.resolution));
  if (options.threads < 0) throw std::invalid_argument("hemicube threads must be 0 (all) or more");
  const auto start = std::chrono::steady_clock::now();

  const int n = static_cast<int>(scene.patches.size());
  FormFactorMatrix f;
  f.patch_count = n;
  f.values.assign(static_cast<std::size_t>(n) * static_cast<std::size_t>(n), 0.0);

  const hemicube::DeltaFactors deltas = hemicube::make_delta_factors(options.resolution);
  const double scale = scene_diagonal(scene);
  const int threads = formfactor::resolve_threads(options.threads);
  formfactor::for_each_row(n, threads, options.progress, [&] {
    // Shared so the std::function stays copyable; one renderer (its buffers) per thread.
    auto renderer = std::make_shared<hemicube::HemicubeRenderer>(scene, deltas, scale);
    return [renderer, &f, n](int i) {
      renderer->render_row(i, f.values.data() + static_cast<std::size_t>(i) * static_cast<std::size_t>(n));
    };
  });

  if (stats) {
    stats->resolution = options.resolution;
    stats->threads = std::min(threads, std::max(n, 1));
    stats->row_sums = hemicube::row_sums(f);
    const hemicube::ReciprocityError r = hemicube::reciprocity_error(scene, f);
    stats->max_reciprocity_error = r.max_relative;
    stats->worst_i = r.i;
    stats->worst_j = r.j;
    stats->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  return f;
}

}  // namespace radbake::formfactor
