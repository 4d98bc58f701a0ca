#include "bake/stage_rule.h"

#include "bake/solve_problem.h"
#include "io/fnv1a.h"

namespace radbake::bake {

std::string target_identity(const BakeOptions& o) {
  std::string id = o.target;
  for (const std::string& a : o.emulator_args) id += ' ' + a;
  return id + " mode=" + std::to_string(static_cast<int>(o.mode)) + (o.count_instructions ? " counted" : "");
}

std::uint64_t solve_key(std::uint64_t geometry_key, const scene::Scene& scene, const scene::PatchMesh& mesh,
                        const ResolvedSettings& s, const BakeOptions& o) {
  Fnv1a h;
  h.value(geometry_key);
  for (const scene::Patch& p : mesh.patches) {
    h.value(patch_reflectance(scene, p));
    h.value(patch_emission(scene, p));
  }
  h.value(s.form_factor_bits);
  h.value(s.tolerance);
  h.value(s.max_shots);
  h.text(target_identity(o));
  return h.h;
}

bool solve_reusable(const std::optional<BakeState>& previous, std::uint64_t geometry_key, std::uint64_t solve_key,
                    std::size_t patch_count) {
  return previous && previous->geometry_key == geometry_key && previous->radiosity.size() == patch_count &&
         previous->solve_key == solve_key;
}

}  // namespace radbake::bake
