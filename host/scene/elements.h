// Receiving elements: every patch (a shooter of the solve) cut into k × k elements, which only
// receive (substructuring, Cohen, Greenberg, Immel and Brock 1986). The solve runs on the patches;
// each element's radiosity then comes from one gather of the patches' (bake/README.md "elements").
//
// The elements are a PatchMesh of their own, so that everything that displays a mesh displays
// them: a quad patch becomes a k × k grid of quads (bilinear in its corners, planar as the patch
// is), a triangle k² triangles. Points on a patch edge are made from the edge's two mesh vertices
// in one order whichever patch asks, so neighbouring patches share them and the element mesh is as
// conforming as the patch mesh (vertex interpolation works across patch edges). An element keeps
// its patch's surface, material and textured reflectance.
#pragma once

#include <vector>

#include "scene/mesher.h"

namespace radbake::scene {

inline constexpr int kMaxElementsPerSide = 16;

struct ElementMesh {
  int per_side = 1;         // k: each patch is k × k elements
  PatchMesh mesh;           // the elements, patch by patch (patch p's are [p·k², (p+1)·k²))
  std::vector<int> parent;  // [element] → its patch in the patch mesh
};

// Throws std::invalid_argument for k outside 1..kMaxElementsPerSide or a patch that is neither a
// triangle nor a quad.
ElementMesh subdivide_patches(const PatchMesh& patches, int per_side);

}  // namespace radbake::scene
