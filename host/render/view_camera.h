// The pinhole camera a view is rendered from, and the `--camera eye,target,up,fov` text that sets it.
#pragma once

#include <string>
#include <string_view>

#include <glm/vec3.hpp>

namespace radbake::render {

struct ViewCamera {
  glm::dvec3 eye{0.0};
  glm::dvec3 target{0.0, 0.0, -1.0};
  glm::dvec3 up{0.0, 1.0, 0.0};
  double vertical_fov_degrees = 40.0;
};

// Throws std::invalid_argument naming the fault: a non-finite number, eye == target, an up vector
// of length zero or along the view direction, a field of view outside (0°, 180°).
void validate(const ViewCamera& camera);

// "ex,ey,ez,tx,ty,tz,ux,uy,uz,fov": ten comma-separated numbers, the eye, the point looked at, the up
// direction (scene coordinates) and the vertical field of view in degrees. Spaces around the
// numbers are allowed. Throws std::invalid_argument quoting the text and naming the field at fault;
// the result is validated.
ViewCamera parse_camera(std::string_view text);

// The same ten numbers back, as parse_camera reads them (round-trips exactly).
std::string to_string(const ViewCamera& camera);

}  // namespace radbake::render
