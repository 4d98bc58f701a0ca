#include "formfactor/cull.h"

#include <map>
#include <stdexcept>
#include <string>

namespace radbake {

CullResult cull_unseen_patches(const FormFactorScene& scene, const FormFactorMatrix& f, std::span<const int> patch_surface) {
  const int n = f.patch_count;
  if (static_cast<std::size_t>(n) != scene.patches.size() ||
      f.values.size() != static_cast<std::size_t>(n) * static_cast<std::size_t>(n))
    throw std::invalid_argument("culling: the form-factor matrix has " + std::to_string(n) + " patches and the scene " +
                                std::to_string(scene.patches.size()));
  if (!patch_surface.empty() && patch_surface.size() != scene.patches.size())
    throw std::invalid_argument("culling: the patch → surface map has " + std::to_string(patch_surface.size()) + " entries for " +
                                std::to_string(n) + " patches");
  CullResult r;
  r.reduced_index.assign(static_cast<std::size_t>(n), -1);
  std::map<int, CulledSurface> by_surface;
  for (int i = 0; i < n; ++i) {
    bool exchanges = false;
    for (int j = 0; j < n && !exchanges; ++j) exchanges = f(i, j) != 0.0;
    if (exchanges) {
      r.reduced_index[static_cast<std::size_t>(i)] = static_cast<int>(r.kept.size());
      r.kept.push_back(i);
      continue;
    }
    const double area = scene.patches[static_cast<std::size_t>(i)].area;
    r.culled.push_back(i);
    r.culled_area += area;
    if (patch_surface.empty()) continue;
    const int surface = patch_surface[static_cast<std::size_t>(i)];
    CulledSurface& s = by_surface[surface];
    s.surface = surface;
    ++s.patches;
    s.area += area;
  }
  for (const auto& [surface, s] : by_surface) r.culled_by_surface.push_back(s);
  for (int i : r.culled)
    for (int j : r.kept) r.culled_column_flux += scene.patches[static_cast<std::size_t>(j)].area * f(j, i);

  const int m = static_cast<int>(r.kept.size());
  r.reduced.patch_count = m;
  r.reduced.values.resize(static_cast<std::size_t>(m) * static_cast<std::size_t>(m));
  for (int a = 0; a < m; ++a)
    for (int b = 0; b < m; ++b) r.reduced(a, b) = f(r.kept[static_cast<std::size_t>(a)], r.kept[static_cast<std::size_t>(b)]);
  return r;
}

}  // namespace radbake
