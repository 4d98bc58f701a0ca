// A surface's own patch size: the scene's patch size (from its extent), but no coarser than the
// surface's own size over kMinPiecesAcross, so a small object (a cabinet in an 8 m room, a box in
// a corner) gets patches of its own scale, not one or two. Internal to radbake_scene.
#pragma once

#include <vector>

#include <glm/vec3.hpp>

namespace radbake::scene {

// Pieces along a surface's longest side, at least (MeshOptions::min_pieces_across). Measured on
// the furnished rooms (docs/bench/furnished-rooms.md): with the contact splits, 4 brings the
// cabinet and the box within 0.2 % at high (they had 6 to 9 patches); the rooms' walls never
// meet it (their patch size is already a twentieth of the room).
inline constexpr int kMinPiecesAcross = 4;

// The longest side of the bounding box of `points`; 0 when empty.
double longest_side(const std::vector<glm::dvec3>& points);

// min(patch_size, the longest side of the bounding box of `points` / min_pieces); patch_size
// itself when min_pieces is 0.
double surface_patch_size(const std::vector<glm::dvec3>& points, double patch_size, int min_pieces);

}  // namespace radbake::scene
