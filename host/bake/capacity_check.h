// Whether the target can hold the meshed scene, decided from the mesh and the handshake before the
// form factors (which take the longest of the stages): a scene too large is refused in seconds,
// saying what would fit. The byte count is choose_mode's (target/remote_solve.h); this adds what
// only the bake knows, the patch size that would give about as many patches as the target takes.
#pragma once

#include <string>

#include "scene/mesher.h"
#include "target/remote_solve.h"

namespace radbake::bake {

// Throws CapacityError with choose_mode's text and, after it, the patch size to use (estimated
// from the patches' total area) and the arena a board would need. The count is the mesh's, before
// the cull: a patch that sees nothing is still counted here.
void check_capacity(const protocol::HelloReply& target, const scene::PatchMesh& mesh, TargetMode mode);

// The patch size (scene units) at which `area` (scene units²) cuts into about `patches` square
// patches, rounded up to 3 significant digits (so not more); 0 when `patches` is 0.
double patch_size_for(double area, std::size_t patches);

}  // namespace radbake::bake
