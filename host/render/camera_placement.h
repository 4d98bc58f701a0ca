// Refusing a camera that sits in a wall or inside a solid, where the view would show the backs of
// surfaces (black) or nothing useful. Two checks, in this order:
// - On a surface: the eye closer than 10⁻³ of the view's extent (view_bounds) to any patch or occluder
//   triangle (for zero-thickness walls; the view's near plane would cut the wall away).
// - Inside a solid: rays from the eye in 64 directions spread evenly over the sphere (a Fibonacci
//   lattice); the eye is inside when at least three quarters of the directions hit something (it
//   is enclosed) and more than half of the hits meet the back of a surface first. A camera outside
//   a box behind one of its walls, looking at the wall's back, is allowed: however close to the
//   wall, half of its rays or more escape.
//   A block resting on a floor with no bottom face (the Cornell blocks) still counts as a solid:
//   its floor is seen from the front, but in fewer directions than its own walls from the back.
#pragma once

#include <vector>

#include "render/view_camera.h"
#include "render/view_triangles.h"
#include "scene/mesher.h"
#include "scene/scene.h"

namespace radbake::render {

// Throws std::invalid_argument naming the eye, the surface and what to do.
void check_camera_placement(const scene::Scene& scene, const scene::PatchMesh& mesh, const std::vector<ViewTriangle>& triangles,
                            const ViewCamera& camera);

}  // namespace radbake::render
