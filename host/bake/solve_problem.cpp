#include "bake/solve_problem.h"

#include <stdexcept>
#include <string>

namespace radbake::bake {

glm::dvec3 patch_reflectance(const scene::Scene& scene, const scene::Patch& patch) {
  if (patch.textured_reflectance) return *patch.textured_reflectance;
  return scene.materials.at(static_cast<std::size_t>(patch.material)).reflectance;
}

glm::dvec3 patch_emission(const scene::Scene& scene, const scene::Patch& patch) {
  return scene.materials.at(static_cast<std::size_t>(patch.material)).emission;
}

RadiosityProblem solve_problem(const scene::Scene& scene, const scene::PatchMesh& mesh, const FormFactorMatrix& f,
                               const std::vector<int>& solved) {
  const int all = static_cast<int>(mesh.patches.size());
  if (f.patch_count != all)
    throw std::invalid_argument("form factors are for " + std::to_string(f.patch_count) + " patches, the mesh has " +
                                std::to_string(all));
  RadiosityProblem p;
  p.patch_count = static_cast<int>(solved.size());
  p.channel_count = mesh.channel_count();
  const auto n = static_cast<std::size_t>(p.patch_count);
  p.form_factors.resize(n * n);
  for (std::size_t a = 0; a < n; ++a) {
    const int i = solved[a];
    if (i < 0 || i >= all) throw std::invalid_argument("solved patch " + std::to_string(i) + " is not in the mesh");
    const scene::Patch& patch = mesh.patches[static_cast<std::size_t>(i)];
    p.area.push_back(patch.area);
    const glm::dvec3 rho = patch_reflectance(scene, patch), e = patch_emission(scene, patch);
    for (int c = 0; c < p.channel_count; ++c) {
      p.reflectance.push_back(rho[c]);
      p.emission.push_back(e[c]);
    }
    for (std::size_t b = 0; b < n; ++b) p.form_factors[a * n + b] = f(i, solved[b]);
  }
  return p;
}

std::vector<glm::dvec3> patch_radiosity(const scene::Scene& scene, const scene::PatchMesh& mesh, const std::vector<int>& solved,
                                        int channels, const std::vector<double>& radiosity) {
  if (radiosity.size() != solved.size() * static_cast<std::size_t>(channels))
    throw std::invalid_argument("radiosity has " + std::to_string(radiosity.size()) + " values for " +
                                std::to_string(solved.size()) + " patches of " + std::to_string(channels) + " channels");
  std::vector<glm::dvec3> out;
  out.reserve(mesh.patches.size());
  for (const scene::Patch& patch : mesh.patches) out.push_back(patch_emission(scene, patch));
  for (std::size_t a = 0; a < solved.size(); ++a) {
    glm::dvec3& b = out.at(static_cast<std::size_t>(solved[a]));
    for (int c = 0; c < 3; ++c)
      b[c] = radiosity[a * static_cast<std::size_t>(channels) + static_cast<std::size_t>(channels == 1 ? 0 : c)];
  }
  return out;
}

}  // namespace radbake::bake
