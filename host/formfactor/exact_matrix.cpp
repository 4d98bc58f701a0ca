#include "formfactor/exact_matrix.h"

#include <vector>

#include "formfactor/exact/polygon_to_polygon.h"
#include "formfactor/exact/prepared_polygon.h"
#include "formfactor/row_scheduler.h"

namespace radbake {

FormFactorMatrix exact_unoccluded_form_factors(const FormFactorScene& scene, const ExactMatrixOptions& options) {
  const int n = static_cast<int>(scene.patches.size());
  std::vector<formfactor::exact::PreparedPolygon> prepared;
  prepared.reserve(scene.patches.size());
  for (const PatchPolygon& p : scene.patches) prepared.emplace_back(p.vertices);

  FormFactorMatrix f;
  f.patch_count = n;
  f.values.assign(static_cast<std::size_t>(n) * n, 0.0);
  // Row i computes the pairs (i, j > i) and writes both F_ij and F_ji: each entry has one writer.
  // Rows shrink as i grows, hence the weights for an honest progress fraction.
  formfactor::for_each_row(
      n, formfactor::resolve_threads(options.threads), options.progress,
      [&] {
        return [&](int i) {
          for (int j = i + 1; j < n; ++j) {
            // A patch without area exchanges nothing; its contour integral is rounding noise and
            // dividing it by the zero area would make inf or NaN. High skips such pairs alike.
            if (!(scene.patches[static_cast<std::size_t>(i)].area > 0) || !(scene.patches[static_cast<std::size_t>(j)].area > 0))
              continue;
            const double af = formfactor::exact::area_form_factor(prepared[static_cast<std::size_t>(i)],
                                                                  prepared[static_cast<std::size_t>(j)], options.quadrature);
            f(i, j) = af / scene.patches[static_cast<std::size_t>(i)].area;
            f(j, i) = af / scene.patches[static_cast<std::size_t>(j)].area;
          }
        };
      },
      [n](int i) { return static_cast<double>(n - i - 1); });
  return f;
}

}  // namespace radbake
