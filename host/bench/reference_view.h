// A solved field's view rendered in the bench's own process with the display stage's code
// (vertex radiosity, view triangles, the rasteriser), from a camera a point's report names: so the
// reference, which is solved in-process and never baked, is seen exactly as each point's view.exr.
#pragma once

#include <vector>

#include <glm/vec3.hpp>

#include "bench/view_difference.h"
#include "image/image.h"
#include "render/view_camera.h"
#include "scene/mesher.h"
#include "scene/scene.h"

namespace radbake::bench {

struct RenderedView {
  image::LinearImage image;  // as the display stage renders view.exr
  // The pixels worth comparing: the front of a patch that does not emit, with its four neighbours
  // too. Left out: the background, backs of surfaces and occluders (black by rule, not by the
  // solve), the lights (their emission dwarfs what the solve adds and the picture clips them), and
  // the pixels beside any of these: there a pixel samples an edge, and two meshes' triangulations
  // of the same edge can put it on either side.
  PixelMask compared;
};

// `radiosity` holds one value per patch of `mesh`. Throws what render::render_view throws (a bad
// size or camera).
RenderedView render_field_view(const scene::Scene& scene, const scene::PatchMesh& mesh, const std::vector<glm::dvec3>& radiosity,
                               const render::ViewCamera& camera, int width, int height);

}  // namespace radbake::bench
