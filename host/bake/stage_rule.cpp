#include "bake/stage_rule.h"

namespace radbake::bake {

std::string target_identity(const BakeOptions& o) {
  std::string id = o.target;
  for (const std::string& a : o.emulator_args) id += ' ' + a;
  return id + " mode=" + std::to_string(static_cast<int>(o.mode)) + (o.count_instructions ? " counted" : "");
}

bool solve_reusable(const std::optional<BakeState>& previous, std::uint64_t geometry_key, std::uint64_t solve_key,
                    std::size_t patch_count) {
  return previous && previous->geometry_key == geometry_key && previous->radiosity.size() == patch_count &&
         previous->solve_key == solve_key;
}

}  // namespace radbake::bake
