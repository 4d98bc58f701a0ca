// Which camera a view is rendered from: `--camera` when given, else the scene's own camera, else a
// default view of the whole scene. Whichever it is must pass check_camera_placement.
//
// The default view looks in through the most open side of the box around everything drawn
// (view_bounds):
// - Each of the box's six sides is scored by how much of it is closed: the area of the triangles
//   lying in that side's plane (within 10⁻³ of the extent) and facing into the box, over the side's
//   area. The Cornell box scores 1 on its five walls and 0 on its open front (−z).
// - The least closed side wins; ties (within 0.01) go to the first of +z, −z, +x, −x, +y, −y, so an
//   object with nothing on its box (a closed solid, a single quad facing +z) is seen from +z.
// - The eye is on the axis through that side's centre, outside, far enough for the whole box to
//   fit the image with a 5% margin at a 40° vertical field of view (seen from a point on that axis
//   the box projects within the side's rectangle). Up is +y, or −z / +z looking down / up.
// - A scene closed on every side (no side less than half closed: a room) is seen from inside: the
//   eye at the box's centre, looking towards −z with a 90° field of view.
// A scene camera that is orthographic (which this renderer does not draw) gives way to the default,
// and the description says so. A scene camera's aspect ratio is not used: the image's size decides.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "render/view_camera.h"
#include "render/view_triangles.h"
#include "scene/mesher.h"
#include "scene/scene.h"

namespace radbake::render {

struct ChosenCamera {
  ViewCamera camera;
  std::string description;  // for reports: "--camera", "the scene's camera 'Camera'", "default: from outside the open -z side"
};

// The default view described above, for an image of the given width / height.
ChosenCamera default_camera(const scene::PatchMesh& mesh, const std::vector<ViewTriangle>& triangles, double aspect_ratio);

// `camera_text` is the --camera option, if any. Throws std::invalid_argument from parse_camera or
// check_camera_placement.
ChosenCamera choose_camera(const scene::Scene& scene, const scene::PatchMesh& mesh, const std::vector<ViewTriangle>& triangles,
                           std::optional<std::string_view> camera_text, double aspect_ratio);

}  // namespace radbake::render
