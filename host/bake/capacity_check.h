// Whether the target can hold the meshed scene, decided from the mesh and the handshake before the
// form factors (which take the longest of the stages): a scene too large is refused in moments,
// saying what would fit. The byte count is choose_mode's (target/remote_solve.h); this adds what
// only the bake knows, a patch size whose mesh the target takes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>

#include "scene/mesher.h"
#include "scene/scene.h"
#include "target/remote_solve.h"

namespace radbake::bake {

// Throws CapacityError with choose_mode's text and, after it, a patch size that fits (found by
// meshing, fitting_patch_size) and the arena a board would need. The count is the mesh's, before
// the cull: a patch that sees nothing is still counted here.
void check_capacity(const protocol::HelloReply& target, const scene::Scene& scene, const scene::PatchMesh& mesh, TargetMode mode);

// The patch size (scene units) at which `area` (scene units²) cuts into about `patches` square
// patches, rounded up to 3 significant digits; 0 when `patches` is 0. Where fitting_patch_size
// starts: a mesh whose patches are at most a square of the patch size has at least area / size².
double patch_size_for(double area, std::size_t patches);

struct FittingSize {
  double patch_size = 0;  // 3 significant digits
  std::size_t patches = 0;
};
// From patch_size_for up in steps of 5% (each rounded up to 3 digits), the first patch size whose
// mesh of `scene` has at most `patches`; none within a bounded number of steps (or for 0).
std::optional<FittingSize> fitting_patch_size(const scene::Scene& scene, double area, std::size_t patches);

}  // namespace radbake::bake
